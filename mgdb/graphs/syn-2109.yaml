id: syn-2109
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.016312551674860638, volume: 0.0003690309247914975,
  height: 0.5064102564102564}
- {id: 1, label: UNLABELED, length: 0.018996368767923818, volume: 0.001033286589416193,
  height: 0.5}
- {id: 2, label: UNLABELED, length: 0.020625999572371025, volume: 0.001180898959332792,
  height: 0.5461538461538461}
- {id: 3, label: UNLABELED, length: 0.01631255167486065, volume: 0.001918960808915787,
  height: 0.5448717948717948}
- {id: 4, label: ARM_B, length: 0.13534252873996916, volume: 0.1174256402686545, height: 0.7039316239316238}
- {id: 5, label: LEG_B, length: 0.2163632439622955, volume: 0.1907151819322459, height: 0.2573047107930828}
- {id: 6, label: LOWBODY, length: 0.09361346442258581, volume: 0.2483578123846778,
  height: 0.6414754835807466}
- {id: 7, label: LEG_A, length: 0.20676835683528713, volume: 0.19927669938740866,
  height: 0.25233100233100225}
- {id: 8, label: BODY, length: 0.019784458797681103, volume: 0.02627500184515462,
  height: 0.7788461538461537}
- {id: 9, label: HEAD, length: 0.08232609908567057, volume: 0.11860653922798729, height: 0.9089994972347915}
- {id: 10, label: ARM_A, length: 0.17355437646649463, volume: 0.09484094767141485,
  height: 0.8229009552538965}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]
