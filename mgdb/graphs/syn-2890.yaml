id: syn-2890
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2722697228590825, volume: 0.24929089190040973,
  height: 0.8936651583710407}
- {id: 1, label: BODY, length: 0.08168751788243796, volume: 0.16482823826032147, height: 0.6588235294117647}
- {id: 2, label: UNLABELED, length: 0.013156298845673165, volume: 0.009454774661203908,
  height: 0.7647058823529412}
- {id: 3, label: LEG_B, length: 0.2500470742962838, volume: 0.25401827923101167, height: 0.3979084967320261}
- {id: 4, label: ARM_A, length: 0.1131962943799014, volume: 0.08771929824561403, height: 0.6997198879551819}
- {id: 5, label: LEG_A, length: 0.2696430917366211, volume: 0.23468851770143923, height: 0.26104328523862375}
edges:
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
