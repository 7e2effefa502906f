id: syn-0036
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24265664317712068, volume: 0.23337037625019844,
  height: 0.2085895036977635}
- {id: 1, label: ARM_B, length: 0.17246252684005633, volume: 0.08112398793459279,
  height: 0.8389483419209935}
- {id: 2, label: LOWBODY, length: 0.09407870108123259, volume: 0.2463883156056517,
  height: 0.5512733829163848}
- {id: 3, label: LEG_A, length: 0.21987793736073147, volume: 0.2330528655342118, height: 0.20384883315917796}
- {id: 4, label: BODY, length: 0.017096622140397588, volume: 0.016193046515319894,
  height: 0.6577266922094509}
- {id: 5, label: HEAD, length: 0.0718321541625839, volume: 0.1062073344975393, height: 0.7468317123489537}
- {id: 6, label: ARM_A, length: 0.1819954152378774, volume: 0.08366407366248611, height: 0.7849462365591396}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
