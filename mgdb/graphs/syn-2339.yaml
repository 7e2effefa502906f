id: syn-2339
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_r+arms_raised+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_r
  left_arm_pose: arms_raised
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.1973043648912886, volume: 0.10025468858532069, height: 0.7961904761904762}
- {id: 1, label: LEG_B, length: 0.20936227152666761, volume: 0.23724627614416918,
  height: 0.40555555555555545}
- {id: 2, label: BODY, length: 0.08125065371544153, volume: 0.16902060662190324, height: 0.5840277777777778}
- {id: 3, label: HEAD, length: 0.0895952569122834, volume: 0.12773018445627846, height: 0.777124183006536}
- {id: 4, label: ARM_A, length: 0.18261832730997105, volume: 0.11136837230840473,
  height: 0.8336917562724013}
- {id: 5, label: LEG_A, length: 0.2398691256443478, volume: 0.2543798718839238, height: 0.23958333333333334}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
