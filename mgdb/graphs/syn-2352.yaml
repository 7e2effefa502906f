id: syn-2352
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+t_pose+arms_forward+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: t_pose
  left_arm_pose: arms_forward
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1727336259265846, volume: 0.1066424297508142, height: 0.8470418470418473}
- {id: 1, label: UNLABELED, length: 0.01181869148470015, volume: 0.008028478376126637,
  height: 0.7662337662337662}
- {id: 2, label: HEAD, length: 0.09517795529557918, volume: 0.1361811709459971, height: 0.8954203691045793}
- {id: 3, label: LEG_B, length: 0.23978144809698299, volume: 0.24653487843671892,
  height: 0.2683982683982684}
- {id: 4, label: BODY, length: 0.06196115284619916, volume: 0.16322048019389532, height: 0.6623376623376622}
- {id: 5, label: ARM_A, length: 0.17874567825297097, volume: 0.1049004014239188, height: 0.8411000763941939}
- {id: 6, label: LEG_A, length: 0.23978144809698299, volume: 0.23449216087252897,
  height: 0.2683982683982684}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
