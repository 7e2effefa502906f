id: syn-1086
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat+rest+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
  left_arm_pose: rest
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16321647249227317, volume: 0.1228511190398962, height: 0.5650584795321637}
- {id: 1, label: LEG_B, length: 0.15763347087046886, volume: 0.08279273434965942,
  height: 0.1630409356725146}
- {id: 2, label: BODY_LEGS, length: 0.08707614629466186, volume: 0.18739863769056114,
  height: 0.42056530214424953}
- {id: 3, label: LOWBODY, length: 0.045768073637225966, volume: 0.08554978916639636,
  height: 0.5789473684210527}
- {id: 4, label: HEAD_UPARM, length: 0.1072206118075688, volume: 0.15893610120012974,
  height: 0.8508771929824562}
- {id: 5, label: BODY, length: 0.014002655422963237, volume: 0.018893934479403178,
  height: 0.682261208576998}
- {id: 6, label: LEG_A, length: 0.23618792518445092, volume: 0.24716185533571194,
  height: 0.23992852501624437}
- {id: 7, label: ARM_A, length: 0.18889464429038724, volume: 0.09641582873824196,
  height: 0.6647173489278753}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
