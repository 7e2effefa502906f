id: syn-1608
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+knee_raised_l+kick_r+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: knee_raised_l
  left_arm_pose: kick_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18214770061047766, volume: 0.09950047252598893,
  height: 0.7684294871794871}
- {id: 1, label: LEG_B, length: 0.2607981137361856, volume: 0.2624544349939246, height: 0.26018099547511314}
- {id: 2, label: BODY, length: 0.07893886007428323, volume: 0.19144052922910756, height: 0.6802413273001509}
- {id: 3, label: LEG_A, length: 0.21564322849775402, volume: 0.24166329148103144,
  height: 0.4687304565353346}
- {id: 4, label: HEAD, length: 0.08283106974817396, volume: 0.10800594032671795, height: 0.9030448717948717}
- {id: 5, label: ARM_A, length: 0.1796410273331255, volume: 0.09693533144322937, height: 0.7925407925407925}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
