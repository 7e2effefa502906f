id: syn-4315
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 480
nodes:
- {id: 0, label: ARM_B, length: 0.17440280934398056, volume: 0.09148963899387462,
  height: 0.6112825788751716}
- {id: 1, label: HEAD_UPARM, length: 0.10049402590269664, volume: 0.16056301316303923,
  height: 0.9021604938271607}
- {id: 2, label: BODY, length: 0.05164224046052471, volume: 0.10530431382770754, height: 0.7366255144032923}
- {id: 3, label: LOWBODY, length: 0.046888683116857295, volume: 0.08966505929884008,
  height: 0.6239711934156378}
- {id: 4, label: ARM_A, length: 0.10754216221154134, volume: 0.08015117946044571,
  height: 0.638888888888889}
- {id: 5, label: LEG_B, length: 0.2659364042253334, volume: 0.25361657760980055, height: 0.2730475040257648}
- {id: 6, label: LEG_A, length: 0.2530936747390661, volume: 0.21921021764629217, height: 0.25957491582491576}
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
