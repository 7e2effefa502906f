id: syn-2892
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together+upper_arm_on_body_l+head_on_shoulder_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.24676905912639854, volume: 0.09136647212718858,
  height: 0.7834868887313963}
- {id: 1, label: BODY_LEGS, length: 0.4680040547588715, volume: 0.6699537130207286,
  height: 0.3633665095163261}
- {id: 2, label: UNLABELED, length: 0.018938846284004104, volume: 0.00925739585429664,
  height: 0.783132530120482}
- {id: 3, label: HEAD_UPARM, length: 0.12668433213840796, volume: 0.14389213121352387,
  height: 0.8975903614457832}
- {id: 4, label: ARM_A, length: 0.1396037076923178, volume: 0.08553028778426244, height: 0.7152821813570069}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
