id: syn-3184
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.16984829920698805, volume: 0.10267857142857144,
  height: 0.7940854326396495}
- {id: 1, label: BODY, length: 0.0720767610744515, volume: 0.15677966101694918, height: 0.6927710843373494}
- {id: 2, label: LEG_A, length: 0.26114672703522207, volume: 0.28147699757869254,
  height: 0.27995618838992326}
- {id: 3, label: UNLABELED, length: 0.011250171768518355, volume: 0.0032536319612590805,
  height: 0.7951807228915664}
- {id: 4, label: HEAD, length: 0.07643763775508618, volume: 0.12220036319612593, height: 0.9036144578313253}
- {id: 5, label: LEG_A, length: 0.06868099655252874, volume: 0.13529055690072642,
  height: 0.570567986230637}
- {id: 6, label: ARM_A, length: 0.12946253637781338, volume: 0.10124092009685232,
  height: 0.7333333333333334}
- {id: 7, label: LEG_B, length: 0.13987688873047405, volume: 0.08519975786924941,
  height: 0.4113003739094308}
- {id: 8, label: UNLABELED, length: 0.045752263227725215, volume: 0.009306900726392252,
  height: 0.5853413654618475}
- {id: 9, label: UNLABELED, length: 0.0254677182711926, volume: 0.0025726392251815985,
  height: 0.5726907630522088}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [6, 9]
- [7, 8]
- [8, 9]
