id: syn-3276
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l+hands_on_head+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_head
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.03214242919053673, volume: 0.002621838371375694,
  height: 0.8853820598006645}
- {id: 1, label: ARM_A, length: 0.15459263248655702, volume: 0.09415484268969773,
  height: 0.8443360840210052}
- {id: 2, label: UNLABELED, length: 0.0191044146959194, volume: 0.0011566933991363356,
  height: 0.8837209302325582}
- {id: 3, label: LEG_B, length: 0.24729784267680674, volume: 0.26657927205428744,
  height: 0.26442721791558993}
- {id: 4, label: BODY, length: 0.0675994451174465, volume: 0.1623997532387415, height: 0.6627906976744186}
- {id: 5, label: UNLABELED, length: 0.012111613728318983, volume: 0.0037785317705120295,
  height: 0.7674418604651163}
- {id: 6, label: LEG_A, length: 0.211236578593016, volume: 0.24090067859346082, height: 0.45171890798786646}
- {id: 7, label: HEAD_BODY_ARMS, length: 0.25591504351139854, volume: 0.22840838988278842,
  height: 0.8915474060822897}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
