id: syn-4597
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 285
nodes:
- {id: 0, label: ARM_B, length: 0.09555207176501053, volume: 0.0941754072751618, height: 0.6138211382113823}
- {id: 1, label: BODY_LEGS, length: 0.08441856269346795, volume: 0.169679387041583,
  height: 0.506678281068525}
- {id: 2, label: LEG_B, length: 0.2335327903575721, volume: 0.14914825559770883, height: 0.20863546473302574}
- {id: 3, label: BODY, length: 0.0979121211373992, volume: 0.15517369634754147, height: 0.6831978319783197}
- {id: 4, label: LEG_A, length: 0.24054455245652423, volume: 0.1469166108755486, height: 0.1926829268292683}
- {id: 5, label: HEAD_UPARM, length: 0.11277506461609997, volume: 0.19720300528155918,
  height: 0.8900299529311084}
- {id: 6, label: ARM_A, length: 0.13526483697392616, volume: 0.08770363758089712,
  height: 0.6908633372048005}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
