id: syn-0704
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+legs_together+walk_r+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: legs_together
  left_arm_pose: walk_r
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.24220569657325633, volume: 0.10161308021507737,
  height: 0.8244863013698629}
- {id: 1, label: BODY_LEGS, length: 0.41737864290629256, volume: 0.6655327554043674,
  height: 0.37079173438588336}
- {id: 2, label: HEAD, length: 0.11656470295759028, volume: 0.12904641720618895, height: 0.896404109589041}
- {id: 3, label: ARM_A, length: 0.22385095756286083, volume: 0.10380774717436629,
  height: 0.684404636459431}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
