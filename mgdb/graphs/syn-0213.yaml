id: syn-0213
topology: ARM*2+BODY_LEGS+HEAD/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.25176448920223454, volume: 0.12348417627920734,
  height: 0.9104729729729729}
- {id: 1, label: BODY_LEGS, length: 0.4112875530522293, volume: 0.6949127477077789,
  height: 0.3605056669572798}
- {id: 2, label: HEAD, length: 0.0851834685433015, volume: 0.06935817805383024, height: 0.8773388773388774}
- {id: 3, label: ARM_A, length: 0.25176448920223465, volume: 0.11224489795918369,
  height: 0.9104729729729729}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
