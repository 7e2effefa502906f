id: syn-3537
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat+rest+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
  left_arm_pose: rest
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10111642376385319, volume: 0.10137329762379622,
  height: 0.6334635416666666}
- {id: 1, label: LEG_B, length: 0.25032556820873253, volume: 0.2743176249358938, height: 0.2533482142857142}
- {id: 2, label: LOWBODY, length: 0.0583958685886952, volume: 0.09214200239329876,
  height: 0.5868055555555557}
- {id: 3, label: BODY, length: 0.03027941872526883, volume: 0.039318479685452164,
  height: 0.7177083333333332}
- {id: 4, label: LEG_A, length: 0.2572029317718321, volume: 0.2664539289988033, height: 0.2496279761904761}
- {id: 5, label: HEAD_UPARM, length: 0.0902700869670919, volume: 0.14416775884665795,
  height: 0.8749999999999999}
- {id: 6, label: ARM_A, length: 0.18285163890841621, volume: 0.08028947518377116,
  height: 0.6753472222222223}
- {id: 7, label: UNLABELED, length: 0.029558063066109933, volume: 0.0019374323323266285,
  height: 0.5406249999999999}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
