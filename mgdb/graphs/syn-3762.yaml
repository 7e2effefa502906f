id: syn-3762
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_B, length: 0.15013029986393706, volume: 0.10926550739683365,
  height: 0.7610735735735735}
- {id: 1, label: LEG_B, length: 0.23091401758835628, volume: 0.13833376589670388,
  height: 0.1998577524893314}
- {id: 2, label: BODY_LEGS, length: 0.16682335665650078, volume: 0.40228393459641837,
  height: 0.6219552886219551}
- {id: 3, label: HEAD, length: 0.0717033627633654, volume: 0.10368543991694784, height: 0.9249249249249248}
- {id: 4, label: BODY, length: 0.02026619189750666, volume: 0.016999740461977678,
  height: 0.8243243243243243}
- {id: 5, label: LEG_A, length: 0.22373860403132587, volume: 0.14118868414222685,
  height: 0.19438669438669431}
- {id: 6, label: ARM_A, length: 0.1364241671990081, volume: 0.08824292758889178, height: 0.7783408408408409}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
