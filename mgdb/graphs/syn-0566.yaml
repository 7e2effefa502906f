id: syn-0566
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19510452717279492, volume: 0.10290734156034302,
  height: 0.7549342105263157}
- {id: 1, label: LEG_B, length: 0.22426783487293903, volume: 0.2574775151641916, height: 0.2530864197530865}
- {id: 2, label: BODY, length: 0.06960050974706024, volume: 0.16345952729554486, height: 0.5969410706252811}
- {id: 3, label: HEAD, length: 0.09143559868447722, volume: 0.11566617862371889, height: 0.8673245614035089}
- {id: 4, label: LEG_A, length: 0.22448700234993368, volume: 0.2619744823258732, height: 0.2585743638375218}
- {id: 5, label: ARM_A, length: 0.19510452717279497, volume: 0.09851495503032838,
  height: 0.7549342105263157}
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
