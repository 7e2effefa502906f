id: syn-4634
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4245
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4245
nodes:
- {id: 0, label: BODY_LEGS, length: 0.20031173652970397, volume: 0.4311605011933174,
  height: 0.5906205467029408}
- {id: 1, label: LEG_A, length: 0.25228578276244784, volume: 0.12984785202863963,
  height: 0.18960050729232722}
- {id: 2, label: ARM_A, length: 0.18831964752923333, volume: 0.0886038186157518, height: 0.719493358047575}
- {id: 3, label: LEG_B, length: 0.22950098043501976, volume: 0.127013723150358, height: 0.19439921849560404}
- {id: 4, label: HEAD_UPARM, length: 0.12958185274359516, volume: 0.2233741050119332,
  height: 0.8913548932572395}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
