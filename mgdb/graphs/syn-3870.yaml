id: syn-3870
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 870
nodes:
- {id: 0, label: BODY_LEGS, length: 0.2129806044251912, volume: 0.14950617283950618,
  height: 0.11912225705329156}
- {id: 1, label: BODY_LEGS, length: 0.2778726892452794, volume: 0.5333333333333333,
  height: 0.5627272727272729}
- {id: 2, label: BODY, length: 0.02086510406361954, volume: 0.01691358024691358, height: 0.8707070707070708}
- {id: 3, label: ARM_A, length: 0.21831148618825932, volume: 0.10444444444444445,
  height: 0.7147335423197493}
- {id: 4, label: ARM_B, length: 0.1777853988622363, volume: 0.08358024691358025, height: 0.7226666666666668}
- {id: 5, label: HEAD, length: 0.09218471721541424, volume: 0.11222222222222222, height: 0.9337995337995337}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
