id: syn-4684
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 645
nodes:
- {id: 0, label: ARM_B, length: 0.12623057715486452, volume: 0.10956394283620374,
  height: 0.6659017020462805}
- {id: 1, label: BODY_LEGS, length: 0.478692886914622, volume: 0.3076584829607915,
  height: 0.22442149550583282}
- {id: 2, label: BODY, length: 0.047558376440129675, volume: 0.07372663979479664,
  height: 0.7861445783132531}
- {id: 3, label: BODY_LEGS, length: 0.12557372450473028, volume: 0.2713081714913888,
  height: 0.608433734939759}
- {id: 4, label: HEAD_UPARM, length: 0.08060814666977939, volume: 0.16907292048369368,
  height: 0.9151271753681394}
- {id: 5, label: ARM_A, length: 0.1413362883158741, volume: 0.0686698424331257, height: 0.7057796403003316}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
