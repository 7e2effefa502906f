id: syn-4121
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_A, length: 0.12101405066160051, volume: 0.07465232222513776,
  height: 0.6575342465753424}
- {id: 1, label: UNLABELED, length: 0.04748472067283604, volume: 0.008134347940173184,
  height: 0.5}
- {id: 2, label: LOWARM_A, length: 0.07240928348249001, volume: 0.05523484649698243,
  height: 0.6095890410958904}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.12124916670940207, volume: 0.20952505903962218,
  height: 0.8835616438356165}
- {id: 4, label: ARM_B, length: 0.05205482953126187, volume: 0.08947782734190503,
  height: 0.7245053272450531}
- {id: 5, label: BODY, length: 0.05785210227958762, volume: 0.09380739963264237, height: 0.6164383561643836}
- {id: 6, label: LEG_B, length: 0.2590261024858589, volume: 0.24521123064812386, height: 0.3143659992975061}
- {id: 7, label: LEG_A, length: 0.2689097441769631, volume: 0.2239569666754133, height: 0.26331811263318106}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
