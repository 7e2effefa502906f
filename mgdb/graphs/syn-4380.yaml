id: syn-4380
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1020
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1020
nodes:
- {id: 0, label: ARM_A, length: 0.15119371259185252, volume: 0.10776974703149199,
  height: 0.6912820512820511}
- {id: 1, label: UNLABELED, length: 0.028247353679781203, volume: 0.0011615900877645846,
  height: 0.641025641025641}
- {id: 2, label: BODY_LEGS, length: 0.16740402806930568, volume: 0.43546721734641197,
  height: 0.6153846153846153}
- {id: 3, label: BODY, length: 0.02356140528980601, volume: 0.01626226122870418, height: 0.8290598290598291}
- {id: 4, label: HEAD, length: 0.06926734353488387, volume: 0.1082860092927207, height: 0.929131054131054}
- {id: 5, label: LEG_A, length: 0.19553777109585, volume: 0.1330665978316985, height: 0.22494172494172493}
- {id: 6, label: LEG_B, length: 0.2040679341887363, volume: 0.12532266391326793, height: 0.19542619542619538}
- {id: 7, label: ARM_B, length: 0.16072045154978448, volume: 0.07266391326794011,
  height: 0.7854700854700855}
edges:
- [0, 2]
- [0, 3]
- [1, 7]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [4, 7]
- [5, 6]
