id: syn-3928
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2610
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2610
nodes:
- {id: 0, label: LEG_B, length: 0.22588686297614843, volume: 0.17608323455814567,
  height: 0.2801948051948051}
- {id: 1, label: BODY, length: 0.11647276690514083, volume: 0.3185829053075201, height: 0.7051587301587301}
- {id: 2, label: LEG_A, length: 0.20269355090848729, volume: 0.18095614381667324,
  height: 0.36554621848739505}
- {id: 3, label: ARM_A, length: 0.19967846371468614, volume: 0.10193599367838799,
  height: 0.7461038961038963}
- {id: 4, label: ARM_B, length: 0.16514109043944153, volume: 0.10970630844198605,
  height: 0.8035714285714286}
- {id: 5, label: HEAD, length: 0.09012726505609578, volume: 0.11273541419728696, height: 0.9099999999999999}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
