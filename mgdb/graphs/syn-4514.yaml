id: syn-4514
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2355
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2355
nodes:
- {id: 0, label: ARM_B, length: 0.1367358657003273, volume: 0.12256742915670875, height: 0.7057971014492755}
- {id: 1, label: LEG_B, length: 0.24585477134323494, volume: 0.21509047456469782,
  height: 0.2616529573051312}
- {id: 2, label: BODY, length: 0.0915411725564279, volume: 0.1673779446910208, height: 0.6304347826086956}
- {id: 3, label: UNLABELED, length: 0.020154156164294338, volume: 0.0069136223967224296,
  height: 0.7608695652173914}
- {id: 4, label: HEAD, length: 0.09757550215566466, volume: 0.15107545237282347, height: 0.891304347826087}
- {id: 5, label: LEG_A, length: 0.26010399309374865, volume: 0.23147832024581763,
  height: 0.2608695652173913}
- {id: 6, label: ARM_A, length: 0.14803453898630214, volume: 0.10549675657220892,
  height: 0.7018633540372672}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
