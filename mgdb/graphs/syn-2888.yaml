id: syn-2888
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18553750394134577, volume: 0.0921333903377512, height: 0.8838330393885949}
- {id: 1, label: LEG_B, length: 0.2764200865731822, volume: 0.2651774262505345, height: 0.2816555872111427}
- {id: 2, label: BODY, length: 0.01338625207749168, volume: 0.012505344164172726,
  height: 0.7805212620027437}
- {id: 3, label: HEAD_UPARM, length: 0.08570906228000476, volume: 0.16117999144933734,
  height: 0.9009924957637377}
- {id: 4, label: LOWBODY, length: 0.07376953491119434, volume: 0.14172723386062422,
  height: 0.6845972957084069}
- {id: 5, label: ARM_A, length: 0.0975049564300263, volume: 0.08646857631466441, height: 0.7277452891487979}
- {id: 6, label: LEG_A, length: 0.26767260378675495, volume: 0.2408080376229158, height: 0.29638028050726467}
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
