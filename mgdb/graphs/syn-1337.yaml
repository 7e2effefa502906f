id: syn-1337
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2202841840712017, volume: 0.2447988904299584, height: 0.46539351851851846}
- {id: 1, label: LOWBODY, length: 0.07278840585424251, volume: 0.16213592233009708,
  height: 0.6868386243386243}
- {id: 2, label: BODY, length: 0.019594582425415983, volume: 0.02538141470180305,
  height: 0.8009259259259258}
- {id: 3, label: ARM_B, length: 0.18306547035610754, volume: 0.09500693481276005,
  height: 0.9072671156004487}
- {id: 4, label: LEG_A, length: 0.24586271163876183, volume: 0.25367545076282944,
  height: 0.2672379826635145}
- {id: 5, label: ARM_A, length: 0.184477595191667, volume: 0.10804438280166437, height: 0.7984126984126986}
- {id: 6, label: HEAD, length: 0.07392705046260332, volume: 0.11095700416088766, height: 0.9163105413105413}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 6]
