id: syn-0805
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l+hands_on_head+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_head
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.16905864931957365, volume: 0.10102952822717502,
  height: 0.8480952380952381}
- {id: 1, label: LEG_B, length: 0.26731315518868937, volume: 0.2648489648150243, height: 0.26277777777777783}
- {id: 2, label: BODY, length: 0.07535956073204846, volume: 0.1620092770675416, height: 0.6675555555555555}
- {id: 3, label: LEG_A, length: 0.21970857481037212, volume: 0.24505034506165857,
  height: 0.44166666666666665}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.26856005994931653, volume: 0.22706188482860054,
  height: 0.8942222222222224}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
