id: syn-3821
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2130
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2130
nodes:
- {id: 0, label: ARM_B, length: 0.1580008086599523, volume: 0.09727822580645162, height: 0.6560409287682014}
- {id: 1, label: LEG_B, length: 0.19656276608182688, volume: 0.07976310483870969,
  height: 0.14155844155844152}
- {id: 2, label: HEAD_UPARM, length: 0.10207649719921928, volume: 0.19669858870967746,
  height: 0.902056277056277}
- {id: 3, label: BODY_LEGS, length: 0.22336422192648306, volume: 0.427671370967742,
  height: 0.5324675324675324}
- {id: 4, label: BODY, length: 0.030942280824599187, volume: 0.03515625000000001,
  height: 0.7670995670995671}
- {id: 5, label: LEG_A, length: 0.18815559541724186, volume: 0.08064516129032259,
  height: 0.14069264069264067}
- {id: 6, label: ARM_A, length: 0.10089782989067744, volume: 0.0827872983870968, height: 0.6761363636363635}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
