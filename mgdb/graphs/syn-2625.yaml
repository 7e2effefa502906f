id: syn-2625
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 1
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.2463898392517504, volume: 0.21482333263642067,
  height: 0.9096296296296296}
- {id: 1, label: UNLABELED, length: 0.013746313178566186, volume: 0.00595860338699561,
  height: 0.8271604938271605}
- {id: 2, label: BODY, length: 0.09038733447725071, volume: 0.21325527911352707, height: 0.7037037037037036}
- {id: 3, label: ARM_A, length: 0.15320859511876989, volume: 0.09659209701024461,
  height: 0.9222679469593049}
- {id: 4, label: LEG_B, length: 0.2507568841414923, volume: 0.2430482960485051, height: 0.2805212620027434}
- {id: 5, label: LEG_A, length: 0.24551103383217066, volume: 0.2263223918043069, height: 0.29061728395061726}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
