id: syn-3782
topology: ARM+BODY+BODY_LEGS+HEAD_BODY_ARMS+HEAD_UPARM+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 960
nodes:
- {id: 0, label: LOWARM_B, length: 0.060675577215165775, volume: 0.05049088359046284,
  height: 0.5645833333333333}
- {id: 1, label: LEG_B, length: 0.23181514573324644, volume: 0.12546219558842278,
  height: 0.18472222222222215}
- {id: 2, label: HEAD_UPARM, length: 0.12685490238294528, volume: 0.19826596965446894,
  height: 0.887280701754386}
- {id: 3, label: BODY, length: 0.03699047950735144, volume: 0.048960856814994264,
  height: 0.6108333333333332}
- {id: 4, label: BODY_LEGS, length: 0.0919017922519285, volume: 0.16996047430830039,
  height: 0.4877777777777778}
- {id: 5, label: LEG_A, length: 0.2366217868791907, volume: 0.12074461303072805, height: 0.18928571428571425}
- {id: 6, label: HEAD_BODY_ARMS, length: 0.06762195922606902, volume: 0.125972204513579,
  height: 0.7007575757575758}
- {id: 7, label: ARM_A, length: 0.05796743192520539, volume: 0.0838964681881933, height: 0.8135416666666667}
- {id: 8, label: LOWARM_A, length: 0.08955092487889739, volume: 0.07624633431085044,
  height: 0.5740384615384615}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 6]
- [3, 8]
- [4, 5]
- [6, 7]
- [6, 8]
