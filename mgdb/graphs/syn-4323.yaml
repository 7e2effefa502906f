id: syn-4323
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 450
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.10960159944216744, volume: 0.13833793622897314,
  height: 0.9054054054054054}
- {id: 1, label: ARM_B, length: 0.18436481839610566, volume: 0.09364800401707256,
  height: 0.7602602602602605}
- {id: 2, label: BODY, length: 0.02900634275688205, volume: 0.0259854381119759, height: 0.7894144144144145}
- {id: 3, label: BODY_LEGS, length: 0.290741743042147, volume: 0.5207130303791112,
  height: 0.5002310002310002}
- {id: 4, label: BODY_LEGS, length: 0.16260800361060262, volume: 0.11021842832036155,
  height: 0.10565110565110562}
- {id: 5, label: ARM_A, length: 0.18609527153519392, volume: 0.089254330906352, height: 0.6927927927927927}
- {id: 6, label: LEG_A, length: 0.0375822212169012, volume: 0.021842832036153653,
  height: 0.22072072072072071}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
