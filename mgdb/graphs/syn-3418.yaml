id: syn-3418
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.16142811206296426, volume: 0.11357741721454852,
  height: 0.6119721038357226}
- {id: 1, label: LEG_B, length: 0.25045417664518993, volume: 0.24699921587550513,
  height: 0.21622971285892634}
- {id: 2, label: BODY, length: 0.08061041121150372, volume: 0.17250738886543218, height: 0.5290812954395241}
- {id: 3, label: HEAD, length: 0.09225310985736333, volume: 0.12365040110983773, height: 0.74625468164794}
- {id: 4, label: LEG_A, length: 0.2403096532331553, volume: 0.23795162555039506, height: 0.2329119850187266}
- {id: 5, label: ARM_A, length: 0.1749445369898235, volume: 0.10531395138428132, height: 0.820054477357848}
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
