id: syn-0126
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19260671262814363, volume: 0.09811203961621788,
  height: 0.8152573529411766}
- {id: 1, label: LEG_B, length: 0.23613923483188762, volume: 0.2661714639430517, height: 0.20472136222910212}
- {id: 2, label: BODY, length: 0.0706178598804924, volume: 0.1801299907149489, height: 0.5009803921568627}
- {id: 3, label: HEAD, length: 0.07912292571344406, volume: 0.10909935004642525, height: 0.7343137254901962}
- {id: 4, label: LEG_A, length: 0.22890655431788876, volume: 0.25147013308573196,
  height: 0.20472136222910212}
- {id: 5, label: ARM_A, length: 0.19260671262814366, volume: 0.09501702259362425,
  height: 0.8152573529411766}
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
