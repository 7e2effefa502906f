id: syn-1792
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.023657979110009317, volume: 0.0006629415664362154,
  height: 0.6144444444444443}
- {id: 1, label: ARM_B, length: 0.17313401589448607, volume: 0.10512359124917131,
  height: 0.7431746031746033}
- {id: 2, label: LEG_B, length: 0.22297862720209707, volume: 0.24661426271427217,
  height: 0.3}
- {id: 3, label: BODY, length: 0.07850826534545316, volume: 0.19225305426650252, height: 0.6674509803921568}
- {id: 4, label: HEAD, length: 0.07699571825053401, volume: 0.11610948006440004, height: 0.8991666666666666}
- {id: 5, label: LEG_A, length: 0.2654811238481874, volume: 0.2352495501467942, height: 0.25730496453900703}
- {id: 6, label: ARM_A, length: 0.159244270349233, volume: 0.10398711999242352, height: 0.7517948717948717}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
