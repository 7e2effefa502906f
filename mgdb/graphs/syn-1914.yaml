id: syn-1914
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_r+rest+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_r
  left_arm_pose: rest
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.27744544509554603, volume: 0.24152707440592128,
  height: 0.45736871823828346}
- {id: 1, label: BODY_ARM, length: 0.09281869074114825, volume: 0.21221269964939615,
  height: 0.6823593073593073}
- {id: 2, label: HEAD_UPARM, length: 0.09916112573244913, volume: 0.18543046357615892,
  height: 0.8958492487904253}
- {id: 3, label: LEG_A, length: 0.30201006469784253, volume: 0.26139462407479547,
  height: 0.2638146167557932}
- {id: 4, label: ARM_A, length: 0.20114954207619634, volume: 0.09885079859758474,
  height: 0.7529260862594195}
- {id: 5, label: UNLABELED, length: 0.027415131656817714, volume: 0.0005843396961433579,
  height: 0.6244588744588743}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
