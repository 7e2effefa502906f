id: syn-2404
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+kick_r+knee_raised_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: kick_r
  left_arm_pose: knee_raised_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.23987229866687262, volume: 0.23264174968167178,
  height: 0.3949156256848564}
- {id: 1, label: ARM_B, length: 0.1310434650462169, volume: 0.11549696651936182, height: 0.7092074592074591}
- {id: 2, label: BODY, length: 0.06922930854868121, volume: 0.15002621526477417, height: 0.6724664224664224}
- {id: 3, label: UNLABELED, length: 0.013811253832420139, volume: 0.006741068084787656,
  height: 0.7692307692307692}
- {id: 4, label: HEAD, length: 0.09056693326547133, volume: 0.14276084188450303, height: 0.8910256410256411}
- {id: 5, label: LEG_A, length: 0.24736562759340394, volume: 0.25825780840386486,
  height: 0.27653133903133903}
- {id: 6, label: ARM_A, length: 0.15607960374622962, volume: 0.09033031233615459,
  height: 0.7640075973409306}
- {id: 7, label: UNLABELED, length: 0.020019270765067862, volume: 0.0014980151299528125,
  height: 0.6217948717948718}
- {id: 8, label: UNLABELED, length: 0.03201223853563637, volume: 0.0022470226949292183,
  height: 0.6089743589743588}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
