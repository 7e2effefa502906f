id: syn-2518
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r+hands_on_hips+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.17002729022586363, volume: 0.11119679210363972,
  height: 0.8365384615384616}
- {id: 1, label: LEG_B, length: 0.2097600078333913, volume: 0.24305983960518202, height: 0.46794871794871784}
- {id: 2, label: HEAD, length: 0.09404767632867347, volume: 0.1359500308451573, height: 0.8842780026990552}
- {id: 3, label: BODY, length: 0.07509989495855522, volume: 0.1262338062924121, height: 0.667094017094017}
- {id: 4, label: UNLABELED, length: 0.010429389087697841, volume: 0.002930289944478717,
  height: 0.5683760683760684}
- {id: 5, label: ARM_A, length: 0.20820971912357325, volume: 0.16070326958667489,
  height: 0.7264328808446455}
- {id: 6, label: LEG_A, length: 0.23242602244224522, volume: 0.21992597162245528,
  height: 0.27004909983633385}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
