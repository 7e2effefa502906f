id: syn-4264
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_B, length: 0.1431807135675995, volume: 0.10713385429795814, height: 0.6364734299516909}
- {id: 1, label: LEG_B, length: 0.2523191944490248, volume: 0.22056970002520795, height: 0.2726449275362318}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.11214832590554658, volume: 0.18956390219309302,
  height: 0.8811728395061729}
- {id: 3, label: BODY, length: 0.07355865834914582, volume: 0.13284597932946812, height: 0.6608796296296298}
- {id: 4, label: LEG_A, length: 0.2647013696622642, volume: 0.2385933955129821, height: 0.2856691919191918}
- {id: 5, label: ARM_A, length: 0.15409173806641904, volume: 0.11129316864129063,
  height: 0.6600241545893719}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
