id: syn-3977
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4230
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4230
nodes:
- {id: 0, label: UNLABELED, length: 0.04121372627436684, volume: 0.0021761392729134662,
  height: 0.4874074074074073}
- {id: 1, label: LEG_A, length: 0.23964142928158216, volume: 0.191884280593958, height: 0.24434988179669018}
- {id: 2, label: LOWARM_A, length: 0.07498275945804488, volume: 0.07987711213517665,
  height: 0.5393939393939394}
- {id: 3, label: LEG_B, length: 0.2583621582146455, volume: 0.23809523809523808, height: 0.2687470449172576}
- {id: 4, label: BODY_ARM, length: 0.09256047713603587, volume: 0.20225294418842804,
  height: 0.6594444444444445}
- {id: 5, label: HEAD_UPARM, length: 0.10731016729476739, volume: 0.17370711725550433,
  height: 0.88}
- {id: 6, label: ARM_A, length: 0.18592928234055747, volume: 0.11200716845878135,
  height: 0.6349425287356322}
edges:
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
