id: syn-1638
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l+upper_arm_on_body_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17380735482274912, volume: 0.09517549625345076,
  height: 0.7318913480885312}
- {id: 1, label: LEG_B, length: 0.2686010389804983, volume: 0.23149730511371103, height: 0.25384867343596457}
- {id: 2, label: LOWBODY, length: 0.08419793969508023, volume: 0.18430393059024583,
  height: 0.6267605633802816}
- {id: 3, label: BODY, length: 0.019608886809381377, volume: 0.019981595898514525,
  height: 0.7535211267605633}
- {id: 4, label: HEAD_UPARM, length: 0.08881979863989124, volume: 0.14013408702510843,
  height: 0.8873239436619719}
- {id: 5, label: LEG_A, length: 0.25968915563323597, volume: 0.23754436703036674,
  height: 0.2861715749039693}
- {id: 6, label: ARM_A, length: 0.10527582541916385, volume: 0.0913632180886026, height: 0.6805040770941438}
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
