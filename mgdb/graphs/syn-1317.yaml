id: syn-1317
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23133303371244515, volume: 0.2272665672855401, height: 0.21892109500805143}
- {id: 1, label: LOWBODY, length: 0.08260053822699924, volume: 0.21859330532592497,
  height: 0.5611111111111111}
- {id: 2, label: BODY, length: 0.018871165311429388, volume: 0.02656186475132132,
  height: 0.6712962962962963}
- {id: 3, label: ARM_B, length: 0.16544094881781007, volume: 0.08171839002574877,
  height: 0.8444444444444443}
- {id: 4, label: LEG_A, length: 0.23458840749233828, volume: 0.2390567827618919, height: 0.2104938271604938}
- {id: 5, label: HEAD, length: 0.07335666310465891, volume: 0.1070605773139992, height: 0.7611111111111112}
- {id: 6, label: ARM_A, length: 0.19380924333431898, volume: 0.09974251253557394,
  height: 0.8096949891067539}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 5]
