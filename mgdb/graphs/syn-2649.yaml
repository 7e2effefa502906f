id: syn-2649
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17583661757861346, volume: 0.09837651865390817,
  height: 0.7522865853658538}
- {id: 1, label: LEG_B, length: 0.2619160852301544, volume: 0.25814428556069235, height: 0.2706703482129161}
- {id: 2, label: BODY, length: 0.08107331734432763, volume: 0.1926674551123535, height: 0.6953610712577715}
- {id: 3, label: HEAD, length: 0.07556842111763581, volume: 0.10837544350069885, height: 0.9077743902439025}
- {id: 4, label: LEG_A, length: 0.2246621874993755, volume: 0.24502741640683795, height: 0.4590901228161216}
- {id: 5, label: ARM_A, length: 0.1809433712298933, volume: 0.09740888076550908, height: 0.7522865853658538}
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
