id: syn-0352
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17369007020375446, volume: 0.09121778052168544,
  height: 0.8827220077220079}
- {id: 1, label: LEG_B, length: 0.27369359466215737, volume: 0.2464886556567372, height: 0.2596319723979298}
- {id: 2, label: BODY, length: 0.023351103427605293, volume: 0.03951227041210064,
  height: 0.7612612612612611}
- {id: 3, label: LOWBODY, length: 0.06961135576321213, volume: 0.15403611668467357,
  height: 0.6489951489951491}
- {id: 4, label: HEAD_UPARM, length: 0.09705884324955413, volume: 0.1611359777743479,
  height: 0.891891891891892}
- {id: 5, label: LEG_A, length: 0.27109488031346135, volume: 0.2299737613829295, height: 0.2596319723979298}
- {id: 6, label: ARM_A, length: 0.09150015238025516, volume: 0.07763543756752586,
  height: 0.7030030030030032}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
