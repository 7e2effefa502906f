id: syn-2885
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together+upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.031934908254885305, volume: 0.0005049484952534842,
  height: 0.7961847389558234}
- {id: 1, label: ARM_B, length: 0.2421431621943774, volume: 0.08796202787315695, height: 0.8237656508386488}
- {id: 2, label: BODY_LEGS, length: 0.4494185779281433, volume: 0.6726923853766916,
  height: 0.3633665095163261}
- {id: 3, label: UNLABELED, length: 0.018359610290335126, volume: 0.009392042011714806,
  height: 0.783132530120482}
- {id: 4, label: HEAD_UPARM, length: 0.12280974949973597, volume: 0.1436073520500909,
  height: 0.8975903614457832}
- {id: 5, label: ARM_A, length: 0.1353339918325229, volume: 0.08584124419309232, height: 0.7152821813570069}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
