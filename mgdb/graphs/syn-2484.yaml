id: syn-2484
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.016443568043041635, volume: 0.000528501321253303,
  height: 0.9111842105263156}
- {id: 1, label: UNLABELED, length: 0.02047445302235031, volume: 0.0018120045300113248,
  height: 0.9122807017543858}
- {id: 2, label: ARM_A, length: 0.1632219143318991, volume: 0.10909777274443186, height: 0.8667574107683}
- {id: 3, label: UNLABELED, length: 0.015043164179999274, volume: 0.00037750094375235937,
  height: 0.9210526315789473}
- {id: 4, label: UNLABELED, length: 0.023714775802603876, volume: 0.001057002642506606,
  height: 0.9155701754385964}
- {id: 5, label: LEG_B, length: 0.2552126223761739, volume: 0.25254813137032844, height: 0.27302631578947373}
- {id: 6, label: BODY, length: 0.016868206026540915, volume: 0.02098905247263118,
  height: 0.756578947368421}
- {id: 7, label: HEAD_UPARM, length: 0.0909034318583021, volume: 0.1733484333710834,
  height: 0.888157894736842}
- {id: 8, label: BODY_ARM, length: 0.07908571338788674, volume: 0.16081540203850508,
  height: 0.6447368421052632}
- {id: 9, label: LEG_A, length: 0.2441326695663275, volume: 0.21102302755756888, height: 0.2763157894736841}
- {id: 10, label: LOWARM_A, length: 0.07489948140487465, volume: 0.06840317100792752,
  height: 0.7105263157894737}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [2, 7]
- [5, 8]
- [5, 9]
- [6, 7]
- [6, 8]
- [6, 10]
- [8, 9]
- [8, 10]
