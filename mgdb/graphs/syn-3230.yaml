id: syn-3230
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r+lunge_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
  left_arm_pose: lunge_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2596110748462873, volume: 0.22577445444834426,
  height: 0.892496709082931}
- {id: 1, label: LEG_B, length: 0.209998765136448, volume: 0.24263696017091407, height: 0.3986710963455149}
- {id: 2, label: BODY, length: 0.07292348516856646, volume: 0.18289333129864183, height: 0.6569767441860465}
- {id: 3, label: UNLABELED, length: 0.012030609160495129, volume: 0.0039676484053105445,
  height: 0.7674418604651163}
- {id: 4, label: LEG_A, length: 0.24060475792456354, volume: 0.24996184953456432,
  height: 0.25844668714348396}
- {id: 5, label: ARM_A, length: 0.15355869021724192, volume: 0.09110331146039981,
  height: 0.8443360840210054}
- {id: 6, label: UNLABELED, length: 0.018976641065527555, volume: 0.0010682130321989928,
  height: 0.8837209302325582}
- {id: 7, label: UNLABELED, length: 0.03229597648087005, volume: 0.0025942316496261253,
  height: 0.8853820598006645}
edges:
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
