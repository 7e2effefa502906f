id: syn-1326
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24726211158853437, volume: 0.2623469528133168, height: 0.2997685185185185}
- {id: 1, label: BODY, length: 0.08723125373289344, volume: 0.21460998761865455, height: 0.6799270990447461}
- {id: 2, label: ARM_B, length: 0.1734918734658122, volume: 0.10620442977025725, height: 0.8787393162393161}
- {id: 3, label: HEAD, length: 0.08149415556050582, volume: 0.11349566652909616, height: 0.9032451923076923}
- {id: 4, label: LEG_A, length: 0.23690477365717377, volume: 0.22052551932865594,
  height: 0.2903069153069153}
- {id: 5, label: ARM_A, length: 0.17361583199508043, volume: 0.08281744394001926,
  height: 0.7096595932802829}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 5]
