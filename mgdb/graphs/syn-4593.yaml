id: syn-4593
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1545
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1545
nodes:
- {id: 0, label: ARM_A, length: 0.18780750534861357, volume: 0.11380624358786456,
  height: 0.7018817204301077}
- {id: 1, label: LEG_A, length: 0.26089114196351487, volume: 0.23882456397479113,
  height: 0.2875886524822695}
- {id: 2, label: LOWBODY, length: 0.06468546188988517, volume: 0.1271434852704089,
  height: 0.6492424242424242}
- {id: 3, label: BODY, length: 0.02933332674390241, volume: 0.028433240510039568,
  height: 0.7391666666666665}
- {id: 4, label: HEAD_UPARM, length: 0.10052151208580146, volume: 0.18225120914553714,
  height: 0.8872807017543861}
- {id: 5, label: ARM_B, length: 0.10473954191512728, volume: 0.08984317748790854,
  height: 0.6710526315789473}
- {id: 6, label: LEG_B, length: 0.2520215100531553, volume: 0.2196980800234501, height: 0.2992753623188406}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
