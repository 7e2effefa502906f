id: syn-0712
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+legs_together+walk_r+head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: legs_together
  left_arm_pose: walk_r
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.2230500226047603, volume: 0.0904423812124522, height: 0.7932159165035877}
- {id: 1, label: BODY_LEGS, length: 0.4262479054208953, volume: 0.6846531949754231,
  height: 0.3773972602739726}
- {id: 2, label: UNLABELED, length: 0.02196247333067411, volume: 0.008629164391043144,
  height: 0.7960426179604261}
- {id: 3, label: HEAD, length: 0.10174602607787415, volume: 0.11348989623156742, height: 0.9103065883887802}
- {id: 4, label: ARM_A, length: 0.22699357256579603, volume: 0.1027853631895139, height: 0.684404636459431}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
