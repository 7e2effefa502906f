id: syn-1145
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_l+walk_r+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_l
  left_arm_pose: walk_r
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18550532762550076, volume: 0.10008695652173911,
  height: 0.7321515298688683}
- {id: 1, label: BODY, length: 0.08810585454844692, volume: 0.19226086956521737, height: 0.6688673708920188}
- {id: 2, label: LEG_B, length: 0.2415723903085582, volume: 0.23852173913043478, height: 0.2747652582159625}
- {id: 3, label: HEAD, length: 0.08337740364706708, volume: 0.1398260869565217, height: 0.8939260563380281}
- {id: 4, label: ARM_A, length: 0.16091053047404996, volume: 0.10930434782608694,
  height: 0.673076923076923}
- {id: 5, label: LEG_A, length: 0.240528493396377, volume: 0.21999999999999997, height: 0.26201654370668453}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
