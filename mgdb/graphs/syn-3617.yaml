id: syn-3617
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat+knee_raised_r+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
  left_arm_pose: knee_raised_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.1305899433366079, volume: 0.10075753260807656, height: 0.6141304347826089}
- {id: 1, label: UNLABELED, length: 0.028184610590049265, volume: 0.0043287577604374326,
  height: 0.5286458333333334}
- {id: 2, label: LOWBODY, length: 0.0657247112442769, volume: 0.05513470410662413,
  height: 0.5052083333333331}
- {id: 3, label: LEG_B, length: 0.21037220994564326, volume: 0.246910064361793, height: 0.24745934959349591}
- {id: 4, label: BODY, length: 0.05110592970547273, volume: 0.0699436122344364, height: 0.5850694444444443}
- {id: 5, label: UNLABELED, length: 0.011429626264332478, volume: 0.0043287577604374326,
  height: 0.6874999999999999}
- {id: 6, label: HEAD_UPARM, length: 0.09145369430840102, volume: 0.16175884262687248,
  height: 0.8515625}
- {id: 7, label: LEG_A, length: 0.2213212306692255, volume: 0.25619411061115227, height: 0.24937996031746026}
- {id: 8, label: ARM_A, length: 0.18981804393599097, volume: 0.1006436179301703, height: 0.7612847222222224}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
