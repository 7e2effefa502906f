id: syn-2177
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_crossed~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
  seed: 1
  index: 0
  pose: arms_crossed
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.3629337606539271, volume: 0.2169761273209549, height: 0.2576448243114908}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.2865027701357596, volume: 0.5744600227358848,
  height: 0.775403608736942}
- {id: 2, label: LEG_A, length: 0.3505634692103133, volume: 0.20856384994316027, height: 0.2818477818477818}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
