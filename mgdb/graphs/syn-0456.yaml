id: syn-0456
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19255378335749784, volume: 0.10861381753764392,
  height: 0.7736344537815125}
- {id: 1, label: LEG_B, length: 0.19413385098099045, volume: 0.1928697962798937, height: 0.26811974789915977}
- {id: 2, label: LEG_A, length: 0.06777997642088629, volume: 0.07606288751107174,
  height: 0.37568681318681324}
- {id: 3, label: HEAD, length: 0.08122992813236618, volume: 0.12223206377325066, height: 0.8750000000000001}
- {id: 4, label: LOWBODY, length: 0.06016052935846801, volume: 0.14227192205491584,
  height: 0.588474025974026}
- {id: 5, label: BODY, length: 0.023165037160211264, volume: 0.0174933569530558, height: 0.7142857142857144}
- {id: 6, label: LEG_A, length: 0.2114775077238015, volume: 0.2630646589902569, height: 0.2780987394957983}
- {id: 7, label: ARM_A, length: 0.16949938686577842, volume: 0.07739149689991141,
  height: 0.8789682539682538}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 7]
