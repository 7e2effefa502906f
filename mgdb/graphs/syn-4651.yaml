id: syn-4651
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 285
nodes:
- {id: 0, label: LEG_B, length: 0.256208068121551, volume: 0.16687088374942563, height: 0.23750000000000004}
- {id: 1, label: BODY_LEGS, length: 0.16765470605131882, volume: 0.37425333129116245,
  height: 0.625}
- {id: 2, label: ARM_A, length: 0.21308221447618905, volume: 0.11801194669934138,
  height: 0.7019969278033794}
- {id: 3, label: LEG_A, length: 0.257186013115622, volume: 0.16702404656149483, height: 0.21650055370985602}
- {id: 4, label: HEAD_UPARM, length: 0.10586899823531917, volume: 0.17383979169857555,
  height: 0.8928571428571428}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
