id: syn-4143
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_B, length: 0.20752259845753565, volume: 0.10638885055885193,
  height: 0.7421052631578946}
- {id: 1, label: LOWBODY, length: 0.07335735201650774, volume: 0.18545605077963292,
  height: 0.6133333333333333}
- {id: 2, label: HEAD, length: 0.09352410874712655, volume: 0.12998482130536773, height: 0.84}
- {id: 3, label: LEG_B, length: 0.231669507117944, volume: 0.24078929212087757, height: 0.24279069767441852}
- {id: 4, label: BODY, length: 0.011705889227356141, volume: 0.016420587829446668,
  height: 0.7199999999999999}
- {id: 5, label: ARM_A, length: 0.16467607014654617, volume: 0.09148613219263142,
  height: 0.8733333333333335}
- {id: 6, label: LEG_A, length: 0.21754447428698365, volume: 0.22947426521319164,
  height: 0.2772649572649572}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 6]
- [4, 5]
