id: syn-3098
topology: ARM*2+BODY_LEGS+HEAD_BODY_UPARMS/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.17628092646185947, volume: 0.08866130212143379,
  height: 0.7091463414634146}
- {id: 1, label: BODY_LEGS, length: 0.45374043866942637, volume: 0.574835405998537,
  height: 0.3300950806118231}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.19953590352883782, volume: 0.24952450621799557,
  height: 0.8531707317073172}
- {id: 3, label: ARM_A, length: 0.1704427313398762, volume: 0.08697878566203364, height: 0.7091463414634146}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
