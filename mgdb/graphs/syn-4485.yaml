id: syn-4485
topology: HEAD_BODY_ARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1635
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1635
nodes:
- {id: 0, label: LOWARM_B, length: 0.10925139908833435, volume: 0.08865374355326339,
  height: 0.6084249084249085}
- {id: 1, label: LEG_B, length: 0.31077241335474676, volume: 0.2118975635781611, height: 0.2653571428571428}
- {id: 2, label: LOWARM_A, length: 0.06088361026165014, volume: 0.09390005335230303,
  height: 0.5870748299319728}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.1941271646258565, volume: 0.35452605370798507,
  height: 0.8212454212454214}
- {id: 4, label: LEG_A, length: 0.32496541266941215, volume: 0.25102258580828735,
  height: 0.2656462585034014}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
