id: syn-2644
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17973364879821097, volume: 0.101644245142003, height: 0.8536585365853656}
- {id: 1, label: LEG_B, length: 0.2623019898329528, volume: 0.25656630365150546, height: 0.2706703482129161}
- {id: 2, label: BODY, length: 0.0811927699785552, volume: 0.18930172966047407, height: 0.6953610712577715}
- {id: 3, label: HEAD, length: 0.07273492924021117, volume: 0.10997224001708307, height: 0.9077743902439025}
- {id: 4, label: LEG_A, length: 0.22832573092945133, volume: 0.2427930813581038, height: 0.45857118145649534}
- {id: 5, label: ARM_A, length: 0.17571093122061857, volume: 0.09972240017083067,
  height: 0.8536585365853657}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
