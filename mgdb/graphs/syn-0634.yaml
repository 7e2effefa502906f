id: syn-0634
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_r+t_pose+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_r
  left_arm_pose: t_pose
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.18853020151917538, volume: 0.10479954827780916,
  height: 0.8338235294117646}
- {id: 1, label: LEG_B, length: 0.22238859013679635, volume: 0.24664031620553362,
  height: 0.41406249999999994}
- {id: 2, label: BODY, length: 0.07068085249312754, volume: 0.1555053642010164, height: 0.619642857142857}
- {id: 3, label: HEAD, length: 0.08413361130582733, volume: 0.12343308865047999, height: 0.8179687499999999}
- {id: 4, label: LEG_A, length: 0.25719327312873796, volume: 0.261321287408244, height: 0.24635416666666674}
- {id: 5, label: ARM_A, length: 0.17707347141633548, volume: 0.10830039525691701,
  height: 0.7738636363636364}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
