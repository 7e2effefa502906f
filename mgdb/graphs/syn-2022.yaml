id: syn-2022
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l+arm_on_body_l+rest
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.027614972241091097, volume: 0.0006706265568116496,
  height: 0.6144444444444443}
- {id: 1, label: ARM_A, length: 0.196995781583005, volume: 0.103659704924315, height: 0.7431746031746033}
- {id: 2, label: LEG_B, length: 0.2544896019080398, volume: 0.24132975665836365, height: 0.2934472934472933}
- {id: 3, label: BODY_ARM, length: 0.11036357920132596, volume: 0.24611994634987544,
  height: 0.6728395061728395}
- {id: 4, label: HEAD_UPARM, length: 0.09697064441504177, volume: 0.17445870856485915,
  height: 0.8933333333333332}
- {id: 5, label: LEG_A, length: 0.3135654206514964, volume: 0.23376125694577501, height: 0.25711583924349873}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
