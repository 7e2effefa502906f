id: syn-4095
topology: ARM+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_A, length: 0.11392708961637778, volume: 0.09643362945796317,
  height: 0.8032894736842104}
- {id: 1, label: LEG_A, length: 0.23159174146446454, volume: 0.19093601132998583,
  height: 0.23223684210526313}
- {id: 2, label: LOWBODY, length: 0.10843844719753071, volume: 0.26857216428479463,
  height: 0.65109649122807}
- {id: 3, label: LOWBODY, length: 0.012499509954497183, volume: 0.010814986481266898,
  height: 0.5029239766081871}
- {id: 4, label: BODY, length: 0.01790158349847761, volume: 0.01557873052658684, height: 0.7923976608187134}
- {id: 5, label: HEAD, length: 0.09059561815295329, volume: 0.1103386120767349, height: 0.9076023391812864}
- {id: 6, label: LEG_A, length: 0.2383705445092389, volume: 0.16518604351744562, height: 0.2427631578947368}
- {id: 7, label: LEG_B, length: 0.18667546560645987, volume: 0.1421398223252221, height: 0.6674890350877193}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 7]
