id: syn-3522
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+legs_together+t_pose+head_on_shoulder_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: legs_together
  left_arm_pose: t_pose
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.24470828880922907, volume: 0.1124872241928696, height: 0.7841956059532246}
- {id: 1, label: BODY_LEGS, length: 0.3938100547903967, volume: 0.653039139060903,
  height: 0.3573706591070163}
- {id: 2, label: HEAD, length: 0.11782131337240682, volume: 0.12084410509228644, height: 0.8909321496512366}
- {id: 3, label: ARM_A, length: 0.24366034302796735, volume: 0.11362953165394098,
  height: 0.8423694779116464}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
