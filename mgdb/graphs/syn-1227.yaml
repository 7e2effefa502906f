id: syn-1227
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1790509086700139, volume: 0.09899782135076253, height: 0.8484848484848484}
- {id: 1, label: LEG_B, length: 0.2657151800811265, volume: 0.2489760348583878, height: 0.2567004169148302}
- {id: 2, label: LOWBODY, length: 0.07452436719005405, volume: 0.14413943355119826,
  height: 0.644538110291535}
- {id: 3, label: BODY, length: 0.028241632946215976, volume: 0.03912854030501089,
  height: 0.7662100456621004}
- {id: 4, label: HEAD_UPARM, length: 0.08997669399287331, volume: 0.15564270152505447,
  height: 0.903303787268332}
- {id: 5, label: LEG_A, length: 0.2627389142519297, volume: 0.22352941176470587, height: 0.2567004169148302}
- {id: 6, label: ARM_A, length: 0.09975230286778645, volume: 0.08958605664488017,
  height: 0.7193123824872414}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
