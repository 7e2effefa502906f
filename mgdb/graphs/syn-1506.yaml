id: syn-1506
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+t_pose+t_pose+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: t_pose
  left_arm_pose: t_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.01990539761720813, volume: 0.000947354175125186,
  height: 0.9577922077922079}
- {id: 1, label: ARM_B, length: 0.17303928331737298, volume: 0.0898633103261605, height: 0.892752408881441}
- {id: 2, label: UNLABELED, length: 0.021420396574032746, volume: 0.0013533631073216945,
  height: 0.9714285714285714}
- {id: 3, label: LEG_B, length: 0.23839155733221257, volume: 0.2426580051427798, height: 0.2631857937980387}
- {id: 4, label: HEAD, length: 0.06949169886578568, volume: 0.1111111111111111, height: 0.908225108225108}
- {id: 5, label: BODY, length: 0.08561090736500412, volume: 0.2239815942617404, height: 0.6825396825396826}
- {id: 6, label: LEG_A, length: 0.2349353940361409, volume: 0.2321017729056706, height: 0.2631857937980387}
- {id: 7, label: ARM_A, length: 0.15720536489224285, volume: 0.09798348897009068,
  height: 0.8480913026367572}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
