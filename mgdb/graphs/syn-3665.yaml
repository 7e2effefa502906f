id: syn-3665
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.15294333417926065, volume: 0.13168896321070234,
  height: 0.5360576923076923}
- {id: 1, label: LEG_B, length: 0.1602568563286225, volume: 0.09304825609173437, height: 0.30275537634408595}
- {id: 2, label: LEG_A, length: 0.06910229368675681, volume: 0.12123745819397995,
  height: 0.4479166666666667}
- {id: 3, label: BODY, length: 0.07970524741989803, volume: 0.1513975155279503, height: 0.568359375}
- {id: 4, label: HEAD_UPARM, length: 0.10149104895618104, volume: 0.15892259913999046,
  height: 0.7598684210526315}
- {id: 5, label: ARM_A, length: 0.19687794649172372, volume: 0.10600812231247014,
  height: 0.8469328703703702}
- {id: 6, label: LEG_A, length: 0.2396232729375573, volume: 0.2376970855231725, height: 0.23039215686274508}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
