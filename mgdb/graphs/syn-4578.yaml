id: syn-4578
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 555
nodes:
- {id: 0, label: UNLABELED, length: 0.023934662553824013, volume: 0.00042918454935622326,
  height: 0.940891472868217}
- {id: 1, label: ARM_A, length: 0.15983276871009708, volume: 0.08137339055793992,
  height: 0.8032945736434108}
- {id: 2, label: LEG_A, length: 0.20031390972211227, volume: 0.15433476394849788,
  height: 0.20348837209302328}
- {id: 3, label: LEG_B, length: 0.20895342602163028, volume: 0.16721030042918456,
  height: 0.1878354203935599}
- {id: 4, label: BODY_LEGS, length: 0.12593655226787498, volume: 0.33484978540772536,
  height: 0.5293927648578811}
- {id: 5, label: BODY, length: 0.01989328539029819, volume: 0.032875536480686696,
  height: 0.6908914728682171}
- {id: 6, label: HEAD, length: 0.06655311746437696, volume: 0.11330472103004292, height: 0.7790697674418605}
- {id: 7, label: ARM_B, length: 0.19458227786978635, volume: 0.11562231759656655,
  height: 0.8285453716370269}
edges:
- [0, 1]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
