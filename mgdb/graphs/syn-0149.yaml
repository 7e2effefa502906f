id: syn-0149
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.21740411774066873, volume: 0.08849816849816851,
  height: 0.6859852476290832}
- {id: 1, label: HEAD, length: 0.10619473593038739, volume: 0.10608058608058608, height: 0.9031963470319636}
- {id: 2, label: BODY_LEGS, length: 0.4263260848278215, volume: 0.7101831501831501,
  height: 0.36544410075121514}
- {id: 3, label: ARM_A, length: 0.25007506150112246, volume: 0.09523809523809523,
  height: 0.6802226027397259}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
