id: syn-1769
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 1
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.26806247807729255, volume: 0.2172989938151943,
  height: 0.9075362318840581}
- {id: 1, label: BODY, length: 0.08909299607694503, volume: 0.198283024093049, height: 0.6879166666666666}
- {id: 2, label: LEG_B, length: 0.2446207671272033, volume: 0.2390842795162928, height: 0.28141843971631203}
- {id: 3, label: ARM_A, length: 0.15309410645084398, volume: 0.11575740792024368,
  height: 0.9119444444444444}
- {id: 4, label: LEG_A, length: 0.24512965226771513, volume: 0.22957629465522017,
  height: 0.28724637681159415}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
