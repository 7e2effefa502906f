id: syn-1116
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat+arms_forward+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
  left_arm_pose: arms_forward
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.20230952269920774, volume: 0.15547996349456567,
  height: 0.5735867446393763}
- {id: 1, label: LEG_B, length: 0.24095518767831225, volume: 0.24541607898448523,
  height: 0.2472735893788526}
- {id: 2, label: LOWBODY, length: 0.049975905635310854, volume: 0.07218119970131917,
  height: 0.5874269005847953}
- {id: 3, label: BODY, length: 0.020397045100490466, volume: 0.02206919439143782,
  height: 0.6998050682261209}
- {id: 4, label: LEG_A, length: 0.2460398849946971, volume: 0.2558699079067452, height: 0.2513850415512465}
- {id: 5, label: HEAD_UPARM, length: 0.09593840630986261, volume: 0.15913050692773584,
  height: 0.8676900584795323}
- {id: 6, label: ARM_A, length: 0.14438404758211895, volume: 0.08985314859371112,
  height: 0.7946198830409356}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
