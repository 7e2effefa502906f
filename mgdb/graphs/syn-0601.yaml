id: syn-0601
topology: ARM*2+BODY_LEGS+HEAD_BODY_UPARMS/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.16038862293705222, volume: 0.09113567403554401,
  height: 0.7183219178082192}
- {id: 1, label: BODY_LEGS, length: 0.5152260667606243, volume: 0.5920026007802341,
  height: 0.35712569093967794}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.17071403746855832, volume: 0.2206328565236238,
  height: 0.882800608828006}
- {id: 3, label: ARM_A, length: 0.15367127283376514, volume: 0.0962288686605982, height: 0.7183219178082192}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
