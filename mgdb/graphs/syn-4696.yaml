id: syn-4696
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2805
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2805
nodes:
- {id: 0, label: LEG_A, length: 0.24257574228448994, volume: 0.2416965888689408, height: 0.2751524390243903}
- {id: 1, label: LOWBODY, length: 0.07193785869416343, volume: 0.1841711549970078,
  height: 0.6529471544715447}
- {id: 2, label: LEG_B, length: 0.25856239946052806, volume: 0.23705864751645725,
  height: 0.26365853658536587}
- {id: 3, label: BODY, length: 0.013602111958756002, volume: 0.015035906642728908,
  height: 0.7669376693766938}
- {id: 4, label: ARM_B, length: 0.12384748996509255, volume: 0.08146319569120289,
  height: 0.7483370288248337}
- {id: 5, label: ARM_A, length: 0.19558284296732623, volume: 0.11168461998803114,
  height: 0.8341702534672405}
- {id: 6, label: HEAD, length: 0.09389155466964394, volume: 0.1288898862956314, height: 0.8902439024390244}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
