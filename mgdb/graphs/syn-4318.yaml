id: syn-4318
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 300
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09495004894566367, volume: 0.1620938171703123,
  height: 0.9054054054054055}
- {id: 1, label: ARM_A, length: 0.1278269586675535, volume: 0.05803514982930839, height: 0.6981981981981983}
- {id: 2, label: UNLABELED, length: 0.014094455645929501, volume: 0.006701226450878746,
  height: 0.7972972972972973}
- {id: 3, label: ARM_B, length: 0.18244735638380472, volume: 0.11872550259198382,
  height: 0.6674856674856674}
- {id: 4, label: BODY_LEGS, length: 0.1302276456817555, volume: 0.32077380199772415,
  height: 0.6351351351351352}
- {id: 5, label: LEG_A, length: 0.23511403839167994, volume: 0.16803641421165763,
  height: 0.21984179301252474}
- {id: 6, label: LEG_B, length: 0.21533949628361304, volume: 0.16563408774813504,
  height: 0.243608473338203}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
