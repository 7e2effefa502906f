id: syn-0861
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1496245667575258, volume: 0.09793351302785265, height: 0.8195976638546397}
- {id: 1, label: LEG_B, length: 0.23451054430747276, volume: 0.2366576819407008, height: 0.33595909342177993}
- {id: 2, label: BODY, length: 0.08021428053981092, volume: 0.18077268643306377, height: 0.693319118692253}
- {id: 3, label: UNLABELED, length: 0.013317843167038811, volume: 0.009793351302785264,
  height: 0.8059701492537313}
- {id: 4, label: HEAD, length: 0.08175768562984853, volume: 0.12300089847259657, height: 0.9168443496801706}
- {id: 5, label: LEG_A, length: 0.23925941685961966, volume: 0.24034141958670258,
  height: 0.2712021288904315}
- {id: 6, label: ARM_A, length: 0.20131566273868354, volume: 0.11150044923629827,
  height: 0.7746268656716419}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
