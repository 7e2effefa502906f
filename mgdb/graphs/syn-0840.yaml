id: syn-0840
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17745787130683555, volume: 0.1046119235095613, height: 0.6352941176470589}
- {id: 1, label: LEG_B, length: 0.249572967037484, volume: 0.2393354676819244, height: 0.22046035805626593}
- {id: 2, label: BODY, length: 0.08029272413480568, volume: 0.20558968590464655, height: 0.5771626297577855}
- {id: 3, label: HEAD, length: 0.08188940114477868, volume: 0.11629315566323441, height: 0.7808823529411765}
- {id: 4, label: LEG_A, length: 0.24635368271325972, volume: 0.22825992904733064,
  height: 0.22046035805626593}
- {id: 5, label: ARM_A, length: 0.1644333536628363, volume: 0.10590983819330277, height: 0.8411764705882354}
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
