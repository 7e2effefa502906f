id: syn-3777
topology: ARM+BODY_UPARM+HEAD_UPARMS_BODY+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 840
nodes:
- {id: 0, label: LOWARM_A, length: 0.07844830444118674, volume: 0.08099489795918367,
  height: 0.5587121212121212}
- {id: 1, label: LEG_B, length: 0.26880560158105504, volume: 0.19387755102040816,
  height: 0.24636994949494948}
- {id: 2, label: BODY_UPARM, length: 0.09292368677862242, volume: 0.18571428571428572,
  height: 0.6592881944444444}
- {id: 3, label: LEG_A, length: 0.28231054213421053, volume: 0.255484693877551, height: 0.2592089371980676}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.10607989319388898, volume: 0.18775510204081633,
  height: 0.8819444444444445}
- {id: 5, label: ARM_A, length: 0.17143197187103637, volume: 0.0961734693877551, height: 0.6901709401709402}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
