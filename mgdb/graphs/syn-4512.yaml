id: syn-4512
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 375
nodes:
- {id: 0, label: LEG_A, length: 0.114363087716942, volume: 0.04412523653879236, height: 0.08243243243243245}
- {id: 1, label: LEG_B, length: 0.114363087716942, volume: 0.09943230689833131, height: 0.33108108108108114}
- {id: 2, label: ARM_A, length: 0.13687180943057847, volume: 0.09581971443316703,
  height: 0.7268847795163585}
- {id: 3, label: LEG_A, length: 0.18697128858898196, volume: 0.1732324101152589, height: 0.29440154440154437}
- {id: 4, label: HEAD, length: 0.08579319274473905, volume: 0.11844142439360054, height: 0.9111969111969112}
- {id: 5, label: BODY_LEGS, length: 0.15367264712554227, volume: 0.35885085153965246,
  height: 0.6288981288981288}
- {id: 6, label: ARM_B, length: 0.16290575208212738, volume: 0.1083777739549286, height: 0.8232432432432432}
- {id: 7, label: UNLABELED, length: 0.02294554261957013, volume: 0.0009461551694477893,
  height: 0.8675675675675675}
- {id: 8, label: UNLABELED, length: 0.022113591974576716, volume: 0.0007741269568209186,
  height: 0.8986486486486487}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
