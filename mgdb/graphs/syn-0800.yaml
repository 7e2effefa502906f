id: syn-0800
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l+hands_on_head+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_head
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.17546838693806116, volume: 0.10446921085218956,
  height: 0.8352941176470589}
- {id: 1, label: LEG_B, length: 0.26451043876611785, volume: 0.26353709332432734,
  height: 0.23186274509803928}
- {id: 2, label: BODY, length: 0.07012986370177558, volume: 0.1570415400202634, height: 0.5831932773109243}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.2724863292239816, volume: 0.2334796802881909,
  height: 0.7864450127877237}
- {id: 4, label: LEG_A, length: 0.2174049813700637, volume: 0.24147247551502868, height: 0.3897058823529412}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
