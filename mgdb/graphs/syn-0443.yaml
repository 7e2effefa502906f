id: syn-0443
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1484211312044776, volume: 0.10369146005509641, height: 0.7247119078104993}
- {id: 1, label: LEG_B, length: 0.22179320545573633, volume: 0.2206060606060606, height: 0.2943401147626499}
- {id: 2, label: HEAD, length: 0.08961189905275548, volume: 0.1181267217630854, height: 0.8934859154929576}
- {id: 3, label: BODY, length: 0.08645724710517237, volume: 0.21079889807162536, height: 0.6552230046948355}
- {id: 4, label: ARM_A, length: 0.19020691705172338, volume: 0.10754820936639119,
  height: 0.7328800388538125}
- {id: 5, label: LEG_A, length: 0.2635096001301348, volume: 0.23922865013774103, height: 0.24454877412623885}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
