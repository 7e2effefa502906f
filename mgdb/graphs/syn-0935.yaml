id: syn-0935
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 1
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.16647490250335803, volume: 0.12083514571552849,
  height: 0.8375430539609643}
- {id: 1, label: LEG_B, length: 0.2567024380433839, volume: 0.23531970421922574, height: 0.29443690637720477}
- {id: 2, label: BODY, length: 0.0994772978140871, volume: 0.22105263157894736, height: 0.7388059701492536}
- {id: 3, label: HEAD_UPARM, length: 0.22754724424890313, volume: 0.20608960417572858,
  height: 0.9449893390191898}
- {id: 4, label: LEG_A, length: 0.2497981173902679, volume: 0.21670291431056984, height: 0.3059701492537313}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
