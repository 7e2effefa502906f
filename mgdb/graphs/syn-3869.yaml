id: syn-3869
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 930
nodes:
- {id: 0, label: LEG_B, length: 0.22874352865182543, volume: 0.22853202958505706,
  height: 0.36125172572480435}
- {id: 1, label: LEG_A, length: 0.2382793155812249, volume: 0.22752914629559984, height: 0.3435717419921017}
- {id: 2, label: LOWBODY, length: 0.08545999849369525, volume: 0.21461702394383853,
  height: 0.8129380053908356}
- {id: 3, label: ARM_B, length: 0.14714512698278798, volume: 0.0901341356399649, height: 0.7427924528301887}
- {id: 4, label: ARM_A, length: 0.1610181527326897, volume: 0.09602607496552588, height: 0.7548567435359889}
- {id: 5, label: BODY, length: 0.018672133123689635, volume: 0.011909239062304124,
  height: 0.8880503144654087}
- {id: 6, label: LOWBODY, length: 0.036712866061334296, volume: 0.02093518866741883,
  height: 0.830188679245283}
- {id: 7, label: HEAD, length: 0.08396887837275281, volume: 0.11031716184029083, height: 0.9421383647798741}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
