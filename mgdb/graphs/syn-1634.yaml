id: syn-1634
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.19418060327022288, volume: 0.09656992084432717,
  height: 0.8451656524678836}
- {id: 1, label: LEG_B, length: 0.2688904689441216, volume: 0.24327176781002638, height: 0.22189614412651823}
- {id: 2, label: BODY, length: 0.019105297624656417, volume: 0.018205804749340367,
  height: 0.660919540229885}
- {id: 3, label: HEAD_UPARM, length: 0.08438652730896655, volume: 0.15659630606860156,
  height: 0.7643678160919539}
- {id: 4, label: LOWBODY, length: 0.08527808567862129, volume: 0.18153034300791557,
  height: 0.5627075351213282}
- {id: 5, label: ARM_A, length: 0.10372170079558991, volume: 0.08416886543535619,
  height: 0.6149425287356323}
- {id: 6, label: LEG_A, length: 0.24443731637782146, volume: 0.2196569920844327, height: 0.23505301612759505}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
