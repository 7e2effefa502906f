id: syn-1212
topology: ARM*2+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LOWARM_A, length: 0.08740865095481067, volume: 0.07723474297290453,
  height: 0.5073529411764706}
- {id: 1, label: LEG_B, length: 0.24280769075654107, volume: 0.21499113699670802,
  height: 0.19103229527104962}
- {id: 2, label: ARM_B, length: 0.041903174493013964, volume: 0.049717227990208494,
  height: 0.5735294117647058}
- {id: 3, label: HEAD_UPARM, length: 0.09816196409535136, volume: 0.15295011395289948,
  height: 0.7205882352941178}
- {id: 4, label: BODY_ARM, length: 0.06632042902434594, volume: 0.0954672068878197,
  height: 0.4627450980392157}
- {id: 5, label: ARM_A, length: 0.18515762899031243, volume: 0.09631130243943614,
  height: 0.8088235294117647}
- {id: 6, label: LEG_A, length: 0.2782404616856245, volume: 0.3133282687600236, height: 0.21292106586224238}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 6]
