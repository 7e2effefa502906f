id: syn-1230
topology: ARM+BODY+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l+upper_arm_on_body_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.16440587109506857, volume: 0.08485639686684072,
  height: 0.8400900900900902}
- {id: 1, label: BODY_ARM, length: 0.0849537795606901, volume: 0.17502175805047868,
  height: 0.6959459459459458}
- {id: 2, label: HEAD_UPARM, length: 0.11188430585097105, volume: 0.1803307223672759,
  height: 0.891891891891892}
- {id: 3, label: BODY, length: 0.01973265316783684, volume: 0.018363794604003482,
  height: 0.5975975975975977}
- {id: 4, label: BODY_LEGS, length: 0.3293250150646435, volume: 0.325065274151436,
  height: 0.29757308328736903}
- {id: 5, label: LOWARM_A, length: 0.07270906972508716, volume: 0.06927763272410792,
  height: 0.6466466466466466}
- {id: 6, label: LEG_A, length: 0.21698930553570273, volume: 0.14708442123585727,
  height: 0.43229166666666674}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
