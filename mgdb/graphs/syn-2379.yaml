id: syn-2379
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_l+walk_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_l
  left_arm_pose: walk_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.19348077109785358, volume: 0.11096166778749157,
  height: 0.800986842105263}
- {id: 1, label: LEG_B, length: 0.23671452581612967, volume: 0.2227452738548905, height: 0.2764177886576906}
- {id: 2, label: BODY, length: 0.08069904433318807, volume: 0.20227153851901664, height: 0.6651589912280701}
- {id: 3, label: HEAD, length: 0.08066052148251417, volume: 0.12358962863334079, height: 0.9000822368421053}
- {id: 4, label: LEG_A, length: 0.24362271902607513, volume: 0.2394829261002764, height: 0.26717058603956695}
- {id: 5, label: ARM_A, length: 0.16482241824423932, volume: 0.10094896510498391,
  height: 0.6717105263157895}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
