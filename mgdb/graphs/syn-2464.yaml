id: syn-2464
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.2659787003139029, volume: 0.23557619120109605,
  height: 0.7594771241830066}
- {id: 1, label: BODY, length: 0.07406552202476922, volume: 0.158091033642868, height: 0.577777777777778}
- {id: 2, label: UNLABELED, length: 0.012982602974464743, volume: 0.005632516364743492,
  height: 0.6666666666666666}
- {id: 3, label: ARM_A, length: 0.18324574921217832, volume: 0.11249809712284974,
  height: 0.8284722222222222}
- {id: 4, label: LEG_B, length: 0.23286343032342208, volume: 0.23945806058760846,
  height: 0.34769647696476963}
- {id: 5, label: LEG_A, length: 0.23086399515126282, volume: 0.24874410108083422,
  height: 0.23958333333333334}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
