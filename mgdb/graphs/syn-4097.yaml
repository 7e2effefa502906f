id: syn-4097
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 450
nodes:
- {id: 0, label: ARM_B, length: 0.13387499003335573, volume: 0.09107757479481071,
  height: 0.8359420289855072}
- {id: 1, label: HEAD, length: 0.08267716395328084, volume: 0.11066984379136884, height: 0.9057777777777777}
- {id: 2, label: BODY, length: 0.11424012505653147, volume: 0.2527137940164152, height: 0.6606666666666666}
- {id: 3, label: ARM_A, length: 0.19283503366704283, volume: 0.14072014826581947,
  height: 0.7169892473118279}
- {id: 4, label: LEG_B, length: 0.23376615719626104, volume: 0.2115435530844586, height: 0.24766666666666662}
- {id: 5, label: UNLABELED, length: 0.01313513312590493, volume: 0.007545671167593329,
  height: 0.52}
- {id: 6, label: LEG_A, length: 0.2294713969676232, volume: 0.18572941487953404, height: 0.2526666666666667}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
