id: syn-3383
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 2
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.22782861750092143, volume: 0.20672990871666366,
  height: 0.25357142857142867}
- {id: 1, label: ARM_B, length: 0.1641563654261759, volume: 0.1774357138595549, height: 0.7115885416666669}
- {id: 2, label: UNLABELED, length: 0.01482009595033103, volume: 0.00662251655629139,
  height: 0.5625}
- {id: 3, label: LOWARM_A, length: 0.059200510715349874, volume: 0.09325219258994091,
  height: 0.6621794871794872}
- {id: 4, label: LEG_A, length: 0.22877693275562785, volume: 0.2223017719706461, height: 0.2660714285714286}
- {id: 5, label: BODY, length: 0.014144310769694026, volume: 0.01199212457490603,
  height: 0.7625000000000001}
- {id: 6, label: HEAD, length: 0.08655203084573476, volume: 0.12541017839031082, height: 0.893287037037037}
- {id: 7, label: ARM_A, length: 0.20452113603616515, volume: 0.156255593341686, height: 0.7158119658119659}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 7]
