id: syn-2891
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l+upper_arm_on_body_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.21408463262375182, volume: 0.15061058344640435,
  height: 0.7063313313313314}
- {id: 1, label: LEG_B, length: 0.25121356240866194, volume: 0.19643043523640538,
  height: 0.24722396815420064}
- {id: 2, label: LOWBODY, length: 0.015272165744278057, volume: 0.013359774553804405,
  height: 0.5255255255255254}
- {id: 3, label: UNLABELED, length: 0.012172786497975263, volume: 0.009497964721845319,
  height: 0.7567567567567567}
- {id: 4, label: BODY, length: 0.07168660232854945, volume: 0.14466130884041334, height: 0.6418918918918919}
- {id: 5, label: HEAD_UPARM, length: 0.08879260111382802, volume: 0.15864732282642732,
  height: 0.8851351351351352}
- {id: 6, label: LEG_A, length: 0.2462270393128304, volume: 0.2412065546393905, height: 0.28349626221966656}
- {id: 7, label: ARM_A, length: 0.10055060997012516, volume: 0.08558605573530947,
  height: 0.6885135135135134}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 7]
