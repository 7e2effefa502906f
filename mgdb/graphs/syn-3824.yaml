id: syn-3824
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2280
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2280
nodes:
- {id: 0, label: LEG_B, length: 0.2925752835435646, volume: 0.24019163537485436, height: 0.2749283211213762}
- {id: 1, label: BODY_ARM, length: 0.07743232523050164, volume: 0.16910526997280853,
  height: 0.6438356164383562}
- {id: 2, label: LEG_A, length: 0.3318514757634349, volume: 0.2589667227761233, height: 0.257134703196347}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.1402203687910543, volume: 0.2369545513401528,
  height: 0.8630136986301372}
- {id: 4, label: ARM_A, length: 0.15792054667144456, volume: 0.09478182053606113,
  height: 0.6556662515566625}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
