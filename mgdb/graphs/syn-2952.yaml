id: syn-2952
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16141448556201898, volume: 0.09112945988940233,
  height: 0.8368421052631579}
- {id: 1, label: LEG_B, length: 0.23558540893466692, volume: 0.24301189303840615,
  height: 0.2374736842105263}
- {id: 2, label: LOWBODY, length: 0.08845947795812949, volume: 0.2108931141580183,
  height: 0.5894736842105263}
- {id: 3, label: BODY, length: 0.011031100993772221, volume: 0.01113552003636088,
  height: 0.6947368421052632}
- {id: 4, label: LEG_A, length: 0.24005593529886574, volume: 0.22793727747897885,
  height: 0.23852631578947367}
- {id: 5, label: HEAD, length: 0.07875057147320019, volume: 0.1202181652905083, height: 0.7842105263157895}
- {id: 6, label: ARM_A, length: 0.18470301977934636, volume: 0.09567457010832513,
  height: 0.8561403508771928}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
