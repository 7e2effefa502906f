id: syn-1170
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: t_pose
nodes:
- {id: 0, label: LOWBODY, length: 0.07171977140043766, volume: 0.17305992575570095,
  height: 0.6714285714285715}
- {id: 1, label: LEG_B, length: 0.23060980555581556, volume: 0.22388191621000536,
  height: 0.2677018633540372}
- {id: 2, label: ARM_B, length: 0.19490612333687127, volume: 0.11428318896941846,
  height: 0.8533834586466166}
- {id: 3, label: LEG_A, length: 0.23920950929623191, volume: 0.2596782747039067, height: 0.2744680851063829}
- {id: 4, label: BODY, length: 0.011865835937416202, volume: 0.013434682694007428,
  height: 0.7714285714285716}
- {id: 5, label: HEAD, length: 0.08204292376737732, volume: 0.1293972070001768, height: 0.8928571428571429}
- {id: 6, label: ARM_A, length: 0.16964603070585013, volume: 0.08626480466678453,
  height: 0.8562770562770564}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
