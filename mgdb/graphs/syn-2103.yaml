id: syn-2103
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2523239973545328, volume: 0.11131249056033832, height: 0.8385899814471244}
- {id: 1, label: BODY_LEGS, length: 0.37711784415141897, volume: 0.6520918290288477,
  height: 0.3529169243454958}
- {id: 2, label: HEAD, length: 0.11823416113951545, volume: 0.1261893973719982, height: 0.8888888888888888}
- {id: 3, label: ARM_A, length: 0.2523239973545328, volume: 0.11040628303881589, height: 0.8385899814471244}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
