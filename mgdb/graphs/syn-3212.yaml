id: syn-3212
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARMS_BODY+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_A, length: 0.23238453030045472, volume: 0.1986927075129942, height: 0.47418699186991875}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.1232940184125791, volume: 0.2254685777287762,
  height: 0.86875}
- {id: 2, label: BODY_LEGS, length: 0.3235275670514768, volume: 0.3435186643565916,
  height: 0.30567528735632177}
- {id: 3, label: BODY_ARM, length: 0.051599603772102445, volume: 0.09875570956056072,
  height: 0.6865740740740741}
- {id: 4, label: ARM_A, length: 0.23223934575565888, volume: 0.13261931012757916,
  height: 0.8503124999999998}
- {id: 5, label: UNLABELED, length: 0.017741034185777414, volume: 0.0003150102378327296,
  height: 0.859375}
- {id: 6, label: UNLABELED, length: 0.01921390052195076, volume: 0.0006300204756654592,
  height: 0.8499999999999999}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
