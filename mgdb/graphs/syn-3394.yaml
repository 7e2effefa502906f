id: syn-3394
topology: FULL+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 1
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_A, length: 0.26498557808931317, volume: 0.09509784671771712,
  height: 0.16471323644319424}
- {id: 1, label: FULL, length: 0.49261212431944734, volume: 0.8079062765887819, height: 0.6707268529575671}
- {id: 2, label: LEG_B, length: 0.24240229759123957, volume: 0.09699587669350088,
  height: 0.19585091420534462}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
