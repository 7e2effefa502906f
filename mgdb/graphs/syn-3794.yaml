id: syn-3794
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1320
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1320
nodes:
- {id: 0, label: ARM_A, length: 0.13688339656717274, volume: 0.07851293383595477,
  height: 0.6868070953436808}
- {id: 1, label: UNLABELED, length: 0.015222479897852173, volume: 0.00571948524632783,
  height: 0.7804878048780488}
- {id: 2, label: HEAD_UPARM, length: 0.09427507327644256, volume: 0.1441570258676719,
  height: 0.8963414634146342}
- {id: 3, label: LEG_A, length: 0.23393513819683562, volume: 0.1458468737813597, height: 0.21504065040650405}
- {id: 4, label: BODY, length: 0.04295569552502271, volume: 0.0742233199012089, height: 0.725609756097561}
- {id: 5, label: ARM_B, length: 0.054272493842672014, volume: 0.09151176394124529,
  height: 0.8130081300813009}
- {id: 6, label: BODY_LEGS, length: 0.11089999300516404, volume: 0.25750682438580524,
  height: 0.5727428326914848}
- {id: 7, label: LEG_B, length: 0.23131272579430354, volume: 0.14285714285714285,
  height: 0.2324763788178422}
- {id: 8, label: LOWARM_A, length: 0.08024300389453456, volume: 0.05966463018328351,
  height: 0.6538461538461539}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [6, 7]
- [6, 8]
