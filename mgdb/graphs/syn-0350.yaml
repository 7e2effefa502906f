id: syn-0350
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.1915012629839359, volume: 0.09481299061105125, height: 0.6815068493150684}
- {id: 1, label: LEG_B, length: 0.2582568267921, volume: 0.24734492842850547, height: 0.4032314717246225}
- {id: 2, label: BODY, length: 0.020412340688208207, volume: 0.022164075727258738,
  height: 0.773972602739726}
- {id: 3, label: HEAD_UPARM, length: 0.08968516181000703, volume: 0.15130060027705095,
  height: 0.8972602739726028}
- {id: 4, label: LEG_A, length: 0.2767378241206655, volume: 0.24211174388179157, height: 0.26891006551518754}
- {id: 5, label: LOWBODY, length: 0.0721566874816131, volume: 0.15314760658765586,
  height: 0.6643835616438356}
- {id: 6, label: ARM_A, length: 0.09124989612347013, volume: 0.08911805448668617,
  height: 0.714041095890411}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]
