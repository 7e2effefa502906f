id: syn-3915
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2340
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2340
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.11570067940539484, volume: 0.17339390006489291,
  height: 0.900326797385621}
- {id: 1, label: BODY_ARM, length: 0.09841132271309914, volume: 0.2199870214146658,
  height: 0.6938271604938272}
- {id: 2, label: LEG_A, length: 0.31864730652469114, volume: 0.27125243348475014,
  height: 0.29478663446054754}
- {id: 3, label: ARM_A, length: 0.18062619933253427, volume: 0.10369889682024659,
  height: 0.7256944444444444}
- {id: 4, label: LEG_B, length: 0.28661449202428063, volume: 0.23166774821544453,
  height: 0.28545875420875416}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
