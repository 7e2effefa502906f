id: syn-2472
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_r+arm_on_body_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.017726378981963175, volume: 0.0005393327683180522,
  height: 0.9111842105263156}
- {id: 1, label: UNLABELED, length: 0.022071725112979116, volume: 0.0018491409199476077,
  height: 0.9122807017543858}
- {id: 2, label: ARM_A, length: 0.17462616455309754, volume: 0.1096386470452269, height: 0.868890977443609}
- {id: 3, label: UNLABELED, length: 0.01621672550899939, volume: 0.00038523769165575163,
  height: 0.9210526315789473}
- {id: 4, label: UNLABELED, length: 0.02556483497066415, volume: 0.0010786655366361044,
  height: 0.9155701754385964}
- {id: 5, label: LEG_B, length: 0.27512250707261293, volume: 0.2503274520379074, height: 0.27302631578947373}
- {id: 6, label: BODY_ARM, length: 0.09817555877016836, volume: 0.22490176438862777,
  height: 0.6584107327141383}
- {id: 7, label: HEAD_UPARM, length: 0.10731793036064231, volume: 0.19539255720779722,
  height: 0.8879142300194931}
- {id: 8, label: LEG_A, length: 0.26317817466887294, volume: 0.2158872024038832, height: 0.2763157894736841}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [2, 7]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
