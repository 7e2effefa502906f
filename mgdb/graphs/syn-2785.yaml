id: syn-2785
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_l+arms_forward+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_l
  left_arm_pose: arms_forward
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1629629313707344, volume: 0.08921409214092141, height: 0.8391927083333334}
- {id: 1, label: LEG_B, length: 0.264714836437277, volume: 0.26048780487804873, height: 0.2311975890985325}
- {id: 2, label: LOWBODY, length: 0.07319473306477467, volume: 0.17658536585365853,
  height: 0.588107638888889}
- {id: 3, label: BODY, length: 0.011482626387605317, volume: 0.014417344173441735,
  height: 0.6770833333333334}
- {id: 4, label: HEAD, length: 0.07801701648226148, volume: 0.11349593495934958, height: 0.7708333333333334}
- {id: 5, label: ARM_A, length: 0.179201817339749, volume: 0.09929539295392953, height: 0.7277199074074073}
- {id: 6, label: LEG_A, length: 0.23042603891759822, volume: 0.2465040650406504, height: 0.3916962174940898}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
