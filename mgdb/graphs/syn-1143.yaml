id: syn-1143
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together+walk_l+head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
  left_arm_pose: walk_l
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.24495444372221567, volume: 0.1090386123943171, height: 0.7799086757990868}
- {id: 1, label: BODY_LEGS, length: 0.3995855908211718, volume: 0.6631221127865424,
  height: 0.3771846953235711}
- {id: 2, label: HEAD, length: 0.11677666135901561, volume: 0.12141549725442344, height: 0.896404109589041}
- {id: 3, label: ARM_A, length: 0.23868330409759683, volume: 0.10642377756471719,
  height: 0.6740670760510156}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
