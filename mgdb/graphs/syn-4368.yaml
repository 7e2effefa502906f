id: syn-4368
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 930
nodes:
- {id: 0, label: UNLABELED, length: 0.032023281350601854, volume: 0.006940664126292869,
  height: 0.9517374517374517}
- {id: 1, label: ARM_B, length: 0.1093485404425406, volume: 0.07934131736526946, height: 0.8790218790218791}
- {id: 2, label: HEAD, length: 0.11260462641886096, volume: 0.128198149156233, height: 0.9238329238329239}
- {id: 3, label: ARM_A, length: 0.18247422927959642, volume: 0.10274904735982582,
  height: 0.8317349607672189}
- {id: 4, label: BODY, length: 0.011829338086385277, volume: 0.010887316276537835,
  height: 0.7972972972972973}
- {id: 5, label: LOWBODY, length: 0.0727256626385559, volume: 0.1850843767011432,
  height: 0.6824324324324325}
- {id: 6, label: LEG_A, length: 0.2418498830320646, volume: 0.24809471965160593, height: 0.2784346846846847}
- {id: 7, label: LEG_B, length: 0.23714443875139443, volume: 0.23870440936309203,
  height: 0.28493387004025295}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
