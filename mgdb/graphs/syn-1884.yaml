id: syn-1884
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19179127792839096, volume: 0.16363636363636364,
  height: 0.6972624798711755}
- {id: 1, label: LEG_B, length: 0.21857656640877499, volume: 0.18800374882849108,
  height: 0.23696271522358484}
- {id: 2, label: LOWBODY, length: 0.020339939012130583, volume: 0.0274601686972821,
  height: 0.5024154589371981}
- {id: 3, label: BODY, length: 0.07321770676354766, volume: 0.16157450796626052, height: 0.6313405797101449}
- {id: 4, label: HEAD, length: 0.0795160505368326, volume: 0.11330834114339268, height: 0.8832054560954818}
- {id: 5, label: ARM_A, length: 0.1923542960841143, volume: 0.15951265229615746, height: 0.6974088713219149}
- {id: 6, label: UNLABELED, length: 0.01311822280275716, volume: 0.0037488284910965324,
  height: 0.5072463768115943}
- {id: 7, label: LEG_A, length: 0.21108594046345175, volume: 0.18275538894095594,
  height: 0.26123188405797104}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
