id: syn-0587
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.27361396035785307, volume: 0.2576470588235294, height: 0.2524366471734893}
- {id: 1, label: BODY_ARM, length: 0.09604822394547534, volume: 0.18256684491978606,
  height: 0.5885547201336675}
- {id: 2, label: HEAD_UPARM, length: 0.1189518568607072, volume: 0.19358288770053472,
  height: 0.8593051255589955}
- {id: 3, label: LEG_A, length: 0.2810807890281715, volume: 0.26352941176470585, height: 0.26315789473684215}
- {id: 4, label: ARM_A, length: 0.23030516980779275, volume: 0.10267379679144384,
  height: 0.8062865497076024}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
