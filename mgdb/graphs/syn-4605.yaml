id: syn-4605
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1725
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1725
nodes:
- {id: 0, label: ARM_A, length: 0.13999574234567436, volume: 0.11058841099163681,
  height: 0.7278911564625851}
- {id: 1, label: LEG_A, length: 0.24562733535400583, volume: 0.1682347670250896, height: 0.2436293436293436}
- {id: 2, label: BODY_LEGS, length: 0.11660465408792273, volume: 0.29077060931899645,
  height: 0.6285714285714287}
- {id: 3, label: BODY, length: 0.019963033253306475, volume: 0.01172341696535245,
  height: 0.773015873015873}
- {id: 4, label: LEG_B, length: 0.2541661275424799, volume: 0.16666666666666669, height: 0.225}
- {id: 5, label: HEAD_UPARM, length: 0.10523531265115654, volume: 0.17704599761051373,
  height: 0.8993650793650796}
- {id: 6, label: ARM_B, length: 0.1184077947654541, volume: 0.07497013142174433, height: 0.7137566137566138}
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
