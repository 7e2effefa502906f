id: syn-3826
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2340
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2340
nodes:
- {id: 0, label: ARM_B, length: 0.12549470794542927, volume: 0.09498646732826396,
  height: 0.6714082503556186}
- {id: 1, label: HEAD_UPARM, length: 0.09734615174763712, volume: 0.181208918675087,
  height: 0.8910969793322733}
- {id: 2, label: LEG_B, length: 0.2564183958117569, volume: 0.2291532413970873, height: 0.2722829212190914}
- {id: 3, label: BODY, length: 0.08645790432449206, volume: 0.11444773811058127, height: 0.6698841698841699}
- {id: 4, label: LOWBODY, length: 0.05462244539064103, volume: 0.045108905786828205,
  height: 0.5615615615615616}
- {id: 5, label: LEG_A, length: 0.2668823520895291, volume: 0.22322464235081843, height: 0.26089354660783237}
- {id: 6, label: ARM_A, length: 0.11277804269051454, volume: 0.11187008635133396,
  height: 0.686936936936937}
edges:
- [0, 1]
- [0, 3]
- [0, 6]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
