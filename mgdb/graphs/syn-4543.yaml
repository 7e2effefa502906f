id: syn-4543
topology: BODY_LEGS+HEAD_BODY_ARMS+HEAD_BODY_UPARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1095
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1095
nodes:
- {id: 0, label: LEG_A, length: 0.06537918882022241, volume: 0.023192578374920027,
  height: 0.09322602280348757}
- {id: 1, label: LEG_B, length: 0.05775862507101398, volume: 0.014955214331413948,
  height: 0.16040688575899842}
- {id: 2, label: BODY_LEGS, length: 0.3019001068686245, volume: 0.46577095329494567,
  height: 0.42816901408450697}
- {id: 3, label: LEG_A, length: 0.08085241617808793, volume: 0.031269993602047345,
  height: 0.05685967657798643}
- {id: 4, label: LEG_B, length: 0.03807034785103472, volume: 0.01975367882277671,
  height: 0.17746478873239438}
- {id: 5, label: HEAD_BODY_ARMS, length: 0.26402132223566144, volume: 0.14435380678182982,
  height: 0.5920910075839653}
- {id: 6, label: UNLABELED, length: 0.016529145736212527, volume: 0.006557901471529111,
  height: 0.676056338028169}
- {id: 7, label: HEAD_BODY_UPARMS, length: 0.17548884723914243, volume: 0.29414587332053743,
  height: 0.8450704225352111}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [2, 6]
- [5, 6]
- [5, 7]
- [6, 7]
