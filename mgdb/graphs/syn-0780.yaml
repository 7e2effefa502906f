id: syn-0780
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l+upper_arm_on_body_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.17846330069167302, volume: 0.0923756906077348, height: 0.8474885844748861}
- {id: 1, label: LOWBODY, length: 0.06408008684610136, volume: 0.1171270718232044,
  height: 0.6773211567732115}
- {id: 2, label: BODY, length: 0.021484522930787918, volume: 0.02011049723756906,
  height: 0.773972602739726}
- {id: 3, label: HEAD_UPARM, length: 0.09273971547690973, volume: 0.15270718232044198,
  height: 0.8972602739726028}
- {id: 4, label: LEG_B, length: 0.31130832547821796, volume: 0.298232044198895, height: 0.2763023017426149}
- {id: 5, label: ARM_A, length: 0.10102269032387541, volume: 0.0980110497237569, height: 0.7203867848509267}
- {id: 6, label: LEG_A, length: 0.23090135825243463, volume: 0.22143646408839773,
  height: 0.4488461063803531}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
