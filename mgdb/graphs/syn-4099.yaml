id: syn-4099
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 270
nodes:
- {id: 0, label: ARM_A, length: 0.20235980041511487, volume: 0.11380917341182241,
  height: 0.7088626739261948}
- {id: 1, label: HEAD_UPARM, length: 0.12633767385772268, volume: 0.17365710080941868,
  height: 0.8942208462332302}
- {id: 2, label: BODY_ARM, length: 0.09917792807888545, volume: 0.2108167770419426,
  height: 0.6845029239766082}
- {id: 3, label: LEG_B, length: 0.18054442247208657, volume: 0.08584743684081432,
  height: 0.13984480431848853}
- {id: 4, label: BODY_LEGS, length: 0.1473274558641211, volume: 0.2689477557027226,
  height: 0.45354864433811803}
- {id: 5, label: LEG_A, length: 0.20063985822816263, volume: 0.0772626931567329, height: 0.15333333333333332}
- {id: 6, label: LOWARM_A, length: 0.04361286108390681, volume: 0.06965906303654648,
  height: 0.6019736842105263}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
