id: syn-3944
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3210
nodes:
- {id: 0, label: LEG_B, length: 0.2438524882466481, volume: 0.25529916823182186, height: 0.3659259259259259}
- {id: 1, label: LEG_A, length: 0.24874305380233802, volume: 0.2527502012342367, height: 0.4095833333333333}
- {id: 2, label: LOWBODY, length: 0.05207193528195346, volume: 0.1198014488865039,
  height: 0.7749999999999999}
- {id: 3, label: BODY, length: 0.016147613953559844, volume: 0.011939898041320098,
  height: 0.8499999999999999}
- {id: 4, label: ARM_A, length: 0.20078115756300763, volume: 0.11148376710491012,
  height: 0.8166666666666667}
- {id: 5, label: ARM_B, length: 0.14324803533856073, volume: 0.09860477595921653,
  height: 0.7468253968253966}
- {id: 6, label: HEAD, length: 0.09515571581393206, volume: 0.1501207405419909, height: 0.9447916666666666}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
