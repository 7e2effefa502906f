id: syn-2976
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.173761809235405, volume: 0.10913982403839162, height: 0.7669035903043558}
- {id: 1, label: LOWBODY, length: 0.05440152099310385, volume: 0.1111757434741511,
  height: 0.6192090395480226}
- {id: 2, label: LEG_B, length: 0.24765052097189735, volume: 0.27513996946120844,
  height: 0.32347917487846545}
- {id: 3, label: BODY, length: 0.028230508004678818, volume: 0.04900748927506726,
  height: 0.7532956685499059}
- {id: 4, label: HEAD, length: 0.08029136071300638, volume: 0.12353668290554788, height: 0.9073446327683616}
- {id: 5, label: LEG_A, length: 0.2304714545242942, volume: 0.24692794299425583, height: 0.2875975248856605}
- {id: 6, label: ARM_A, length: 0.1851928255576143, volume: 0.08507234785137789, height: 0.8726079825041008}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
