id: syn-3690
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.20768578542355057, volume: 0.11168519074797237,
  height: 0.9033055298115539}
- {id: 1, label: LEG_B, length: 0.2632799246227614, volume: 0.2492640432562331, height: 0.2676365840721376}
- {id: 2, label: BODY, length: 0.02360139783015299, volume: 0.0328026434364674, height: 0.7461847389558233}
- {id: 3, label: HEAD_UPARM, length: 0.10204235992872171, volume: 0.1868428957644938,
  height: 0.8855421686746988}
- {id: 4, label: LOWBODY, length: 0.06145579902919947, volume: 0.12105737458696304,
  height: 0.6445783132530121}
- {id: 5, label: LEG_A, length: 0.2576819535609447, volume: 0.2321417843196155, height: 0.2621254247760272}
- {id: 6, label: LOWARM_A, length: 0.08425277960466918, volume: 0.06620606788825473,
  height: 0.7129852744310575}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
