id: syn-3568
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat+arm_raised_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
  left_arm_pose: arm_raised_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10815029547658128, volume: 0.10959061637534499,
  height: 0.521870286576169}
- {id: 1, label: LOWBODY, length: 0.06653194097436142, volume: 0.09717111315547379,
  height: 0.47435897435897434}
- {id: 2, label: LEG_B, length: 0.24869502970143756, volume: 0.26368445262189516,
  height: 0.20293933708567852}
- {id: 3, label: BODY, length: 0.03389834142454742, volume: 0.04755059797608096, height: 0.5833333333333334}
- {id: 4, label: LEG_A, length: 0.2624935270727956, volume: 0.26241950321987123, height: 0.20421245421245415}
- {id: 5, label: HEAD_UPARM, length: 0.09609835617013895, volume: 0.14362925482980682,
  height: 0.7179487179487178}
- {id: 6, label: ARM_A, length: 0.1841325091801378, volume: 0.07595446182152714, height: 0.8076923076923077}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
