id: syn-3844
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARM+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 90
nodes:
- {id: 0, label: BODY_LEGS, length: 0.498683268504615, volume: 0.24594662010476429,
  height: 0.2008095051573313}
- {id: 1, label: HEAD_UPARM, length: 0.08193339734715276, volume: 0.18034422549264156,
  height: 0.9189189189189189}
- {id: 2, label: BODY_ARM, length: 0.10188531750267399, volume: 0.20104764280369172,
  height: 0.7297297297297298}
- {id: 3, label: BODY_LEGS, length: 0.09944984249269598, volume: 0.1868296333250187,
  height: 0.5267267267267267}
- {id: 4, label: ARM_A, length: 0.15658891520992066, volume: 0.11112496882015467,
  height: 0.7321867321867322}
- {id: 5, label: LOWARM_A, length: 0.06145925894294169, volume: 0.07470690945372913,
  height: 0.6171171171171171}
edges:
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
