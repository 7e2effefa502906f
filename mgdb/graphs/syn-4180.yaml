id: syn-4180
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 60
nodes:
- {id: 0, label: LEG_A, length: 0.17286762774801778, volume: 0.10352673492605234,
  height: 0.1767901234567901}
- {id: 1, label: BODY_LEGS, length: 0.21173117181825912, volume: 0.490961951712805,
  height: 0.5799999999999997}
- {id: 2, label: LEG_B, length: 0.18145716665106496, volume: 0.09101251422070535,
  height: 0.17571428571428568}
- {id: 3, label: ARM_B, length: 0.18244439753402186, volume: 0.09847048413601316,
  height: 0.7558730158730159}
- {id: 4, label: UNLABELED, length: 0.01740562582914035, volume: 0.008848438882568576,
  height: 0.8281481481481481}
- {id: 5, label: HEAD, length: 0.06693527318891182, volume: 0.10390595373530527, height: 0.9259259259259257}
- {id: 6, label: ARM_A, length: 0.16715873723058414, volume: 0.10327392238655037,
  height: 0.719047619047619}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
