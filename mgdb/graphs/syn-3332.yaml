id: syn-3332
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.22224905525740274, volume: 0.2562507549220921, height: 0.28735632183908044}
- {id: 1, label: ARM_B, length: 0.16807121526026167, volume: 0.11577485203526998,
  height: 0.8598629977940322}
- {id: 2, label: LEG_A, length: 0.2405565885282162, volume: 0.23124773523372394, height: 0.2951724137931035}
- {id: 3, label: LOWBODY, length: 0.06234931898597732, volume: 0.16070781495349684,
  height: 0.655683269476373}
- {id: 4, label: BODY, length: 0.018093196603090094, volume: 0.020654668438217182,
  height: 0.7634099616858236}
- {id: 5, label: HEAD, length: 0.07452941799136374, volume: 0.12652494262592104, height: 0.8735632183908046}
- {id: 6, label: ARM_A, length: 0.13265958772184425, volume: 0.084732455610581, height: 0.7190293742017879}
- {id: 7, label: UNLABELED, length: 0.019491951049272576, volume: 0.001449450416716995,
  height: 0.5632183908045977}
- {id: 8, label: UNLABELED, length: 0.023660980084758094, volume: 0.0018118130208962437,
  height: 0.5620689655172414}
- {id: 9, label: UNLABELED, length: 0.019169344258906675, volume: 0.00036236260417924876,
  height: 0.5402298850574713}
- {id: 10, label: UNLABELED, length: 0.019169344258906644, volume: 0.000483150138905665,
  height: 0.528735632183908}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
- [8, 9]
- [8, 10]
- [9, 10]
