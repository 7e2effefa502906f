id: syn-1281
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l+head_on_shoulder_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.19958384178579677, volume: 0.12110726643598616,
  height: 0.8209056860742254}
- {id: 1, label: BODY, length: 0.07875165148608855, volume: 0.1695501730103806, height: 0.5674157303370786}
- {id: 2, label: LEG_B, length: 0.2621660292082303, volume: 0.2743323573773401, height: 0.23667224480038243}
- {id: 3, label: HEAD_UPARM, length: 0.24677339821384742, volume: 0.2157749977819182,
  height: 0.7650663942798774}
- {id: 4, label: LEG_A, length: 0.21272507930603693, volume: 0.21923520539437494,
  height: 0.37522176227084575}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
