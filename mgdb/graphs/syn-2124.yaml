id: syn-2124
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.22826606265742042, volume: 0.09775784753363227,
  height: 0.8603372434017595}
- {id: 1, label: BODY_ARM, length: 0.12396896453234961, volume: 0.2833333333333333,
  height: 0.5905103668261564}
- {id: 2, label: HEAD_UPARM, length: 0.10141695747455881, volume: 0.1819880418535127,
  height: 0.7840909090909091}
- {id: 3, label: LEG_B, length: 0.26326710043120544, volume: 0.21973094170403584,
  height: 0.24467893217893208}
- {id: 4, label: LEG_A, length: 0.2830809149044658, volume: 0.2171898355754858, height: 0.22836700336700322}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
