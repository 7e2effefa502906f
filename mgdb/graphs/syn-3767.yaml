id: syn-3767
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 510
nodes:
- {id: 0, label: ARM_B, length: 0.14235517333847317, volume: 0.0990663900414938, height: 0.6939792663476876}
- {id: 1, label: LEG_B, length: 0.2095611736901642, volume: 0.15313796680497926, height: 0.20706371191135725}
- {id: 2, label: UNLABELED, length: 0.015122655594747538, volume: 0.009465767634854773,
  height: 0.7909356725146199}
- {id: 3, label: HEAD, length: 0.08789980601806631, volume: 0.1161825726141079, height: 0.9073099415204677}
- {id: 4, label: BODY_LEGS, length: 0.1493137278263718, volume: 0.366441908713693,
  height: 0.6118421052631579}
- {id: 5, label: LEG_A, length: 0.22553371881824075, volume: 0.1508039419087137, height: 0.20175438596491221}
- {id: 6, label: ARM_A, length: 0.17021374471393616, volume: 0.10490145228215769,
  height: 0.7141560798548094}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
