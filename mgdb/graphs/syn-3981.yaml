id: syn-3981
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4350
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4350
nodes:
- {id: 0, label: ARM_A, length: 0.13927507740970618, volume: 0.09885736294774683,
  height: 0.611842105263158}
- {id: 1, label: LEG_A, length: 0.2761632553932335, volume: 0.2503530620105277, height: 0.26}
- {id: 2, label: BODY, length: 0.07236341126631284, volume: 0.13981255616895621, height: 0.6578947368421053}
- {id: 3, label: ARM_B, length: 0.030957447701238514, volume: 0.07112594684811915,
  height: 0.7785087719298246}
- {id: 4, label: LEG_B, length: 0.24691590021518658, volume: 0.23096674797791758,
  height: 0.28438995215311014}
- {id: 5, label: HEAD, length: 0.08664529541302256, volume: 0.1233791244062139, height: 0.9013157894736841}
- {id: 6, label: ARM_A, length: 0.14767961260129975, volume: 0.08550519964051868,
  height: 0.7132675438596492}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
