id: syn-2494
topology: ARM+BODY_ARM+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+walk_r+hand_on_belly_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: walk_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.017799882959064386, volume: 0.0005402068220404382,
  height: 0.9111842105263156}
- {id: 1, label: UNLABELED, length: 0.022163247446950394, volume: 0.0018521376755672168,
  height: 0.9122807017543858}
- {id: 2, label: ARM_A, length: 0.1752525503385799, volume: 0.11066522611514121, height: 0.8670112781954885}
- {id: 3, label: UNLABELED, length: 0.016283969576255483, volume: 0.0003858620157431702,
  height: 0.9210526315789473}
- {id: 4, label: UNLABELED, length: 0.025670841789439264, volume: 0.0010804136440808764,
  height: 0.9155701754385964}
- {id: 5, label: BODY_ARM, length: 0.09453378188133242, volume: 0.2096774193548387,
  height: 0.6584107327141383}
- {id: 6, label: LEG_B, length: 0.27626332655303076, volume: 0.25019293100787154,
  height: 0.27302631578947373}
- {id: 7, label: HEAD_BODY_ARMS, length: 0.10776293352252916, volume: 0.20944590214539277,
  height: 0.8879142300194931}
- {id: 8, label: LEG_A, length: 0.26426946593281825, volume: 0.21615990121932394,
  height: 0.2763157894736841}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [2, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
