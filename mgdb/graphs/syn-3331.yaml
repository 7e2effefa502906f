id: syn-3331
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.027761771991505285, volume: 0.002199369910241931,
  height: 0.9693877551020408}
- {id: 1, label: ARM_A, length: 0.17513036322853343, volume: 0.09451346371039648,
  height: 0.8153547133138969}
- {id: 2, label: UNLABELED, length: 0.027761771991505257, volume: 0.0002972121500326934,
  height: 0.9897959183673469}
- {id: 3, label: UNLABELED, length: 0.018292748561519363, volume: 0.0011888486001307736,
  height: 0.9540816326530612}
- {id: 4, label: BODY_ARM, length: 0.12389202476514702, volume: 0.2872852642216014,
  height: 0.581794622610949}
- {id: 5, label: HEAD_UPARM, length: 0.08608043033197524, volume: 0.15074600249658207,
  height: 0.769982993197279}
- {id: 6, label: LEG_B, length: 0.2798435895550671, volume: 0.235927004695952, height: 0.23061224489795917}
- {id: 7, label: LEG_A, length: 0.26123729957474745, volume: 0.2278428342150627, height: 0.23531861724281553}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
