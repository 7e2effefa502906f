id: syn-0845
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18291493948587145, volume: 0.10181014702133084,
  height: 0.8184775536759923}
- {id: 1, label: LEG_B, length: 0.22859086268020531, volume: 0.2805302965921645, height: 0.27358490566037735}
- {id: 2, label: BODY, length: 0.04802309075425369, volume: 0.1139627772584346, height: 0.6058700209643605}
- {id: 3, label: HEAD, length: 0.13537794771902104, volume: 0.13427381660576185, height: 0.9040880503144653}
- {id: 4, label: LEG_A, length: 0.222178219874777, volume: 0.26599813036457887, height: 0.27358490566037735}
- {id: 5, label: ARM_A, length: 0.18291493948587143, volume: 0.10342483215772923,
  height: 0.8184775536759923}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
