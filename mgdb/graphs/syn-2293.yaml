id: syn-2293
topology: ARM_C+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_C, length: 0.37492447257216344, volume: 0.19148936170212766,
  height: 0.782140340279875}
- {id: 1, label: BODY, length: 0.07984202349002158, volume: 0.03402798018070533, height: 0.836284927194018}
- {id: 2, label: BODY_LEGS, length: 0.43758871672276145, volume: 0.6367677062081025,
  height: 0.3659007659007659}
- {id: 3, label: HEAD, length: 0.10764478721505354, volume: 0.1377149519090644, height: 0.9076479076479076}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
