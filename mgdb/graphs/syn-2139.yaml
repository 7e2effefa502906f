id: syn-2139
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.03388120300439365, volume: 0.004265163015976289,
  height: 0.7044025157232703}
- {id: 1, label: ARM_B, length: 0.13925519468367006, volume: 0.09332755006144726,
  height: 0.7845283018867923}
- {id: 2, label: UNLABELED, length: 0.020597114885741806, volume: 0.000722908985758693,
  height: 0.7216981132075471}
- {id: 3, label: BODY, length: 0.07726756830045853, volume: 0.05747126436781609, height: 0.6899371069182391}
- {id: 4, label: HEAD, length: 0.06925045304119337, volume: 0.12202703679606737, height: 0.8957023060796644}
- {id: 5, label: LOWBODY, length: 0.04479294206650904, volume: 0.07004988072001735,
  height: 0.6505503144654087}
- {id: 6, label: UNLABELED, length: 0.016013400103533, volume: 0.005783271886069544,
  height: 0.7557651991614255}
- {id: 7, label: LEG_B, length: 0.22940158057397741, volume: 0.27658497795127596,
  height: 0.31400521552385335}
- {id: 8, label: ARM_A, length: 0.1528656649427236, volume: 0.11212318369117327, height: 0.8811769991015275}
- {id: 9, label: LEG_A, length: 0.21667487839779967, volume: 0.25764476252439816,
  height: 0.2881496193313472}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 9]
- [6, 8]
- [7, 9]
