id: syn-4567
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 195
nodes:
- {id: 0, label: LEG_B, length: 0.23183552099872143, volume: 0.22061276446317268,
  height: 0.23482208848062505}
- {id: 1, label: ARM_B, length: 0.15775115486279545, volume: 0.11772451935738741,
  height: 0.8246753246753247}
- {id: 2, label: HEAD, length: 0.12395829067297441, volume: 0.14256869458344307, height: 0.8591191417278373}
- {id: 3, label: BODY, length: 0.08609274232300664, volume: 0.21780352910192258, height: 0.6102622867328749}
- {id: 4, label: LEG_A, length: 0.24763314443162682, volume: 0.2208761302782899, height: 0.2223534041715859}
- {id: 5, label: ARM_A, length: 0.1345635524449392, volume: 0.07663945219910456, height: 0.8025383707201887}
- {id: 6, label: UNLABELED, length: 0.018165594265936093, volume: 0.0037749100166798353,
  height: 0.9805194805194805}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
