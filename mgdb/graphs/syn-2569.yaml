id: syn-2569
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24307361894260576, volume: 0.23337198271318643,
  height: 0.22360863537334122}
- {id: 1, label: LOWBODY, length: 0.07874853065892874, volume: 0.19215768946980077,
  height: 0.5559516735987324}
- {id: 2, label: ARM_B, length: 0.1608175048679824, volume: 0.09296932644671656, height: 0.8333333333333333}
- {id: 3, label: LEG_A, length: 0.2542794581855733, volume: 0.2604616844102456, height: 0.24852693602693604}
- {id: 4, label: BODY, length: 0.013076849354630122, volume: 0.01644355433751449,
  height: 0.6554433221099889}
- {id: 5, label: HEAD, length: 0.07857486375952598, volume: 0.1101507325814272, height: 0.7373737373737375}
- {id: 6, label: ARM_A, length: 0.17142917423075368, volume: 0.09444503004110887,
  height: 0.7508417508417508}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
