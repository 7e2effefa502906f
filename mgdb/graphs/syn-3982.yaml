id: syn-3982
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4380
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4380
nodes:
- {id: 0, label: ARM_A, length: 0.12653099851465457, volume: 0.10641827229807325,
  height: 0.6467181467181468}
- {id: 1, label: LEG_A, length: 0.2880579036626733, volume: 0.24384330738803117, height: 0.2722606327257489}
- {id: 2, label: BODY, length: 0.05185759411265806, volume: 0.07528390965930842, height: 0.7149292149292149}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.13072502819632353, volume: 0.2137297435243078,
  height: 0.8783783783783784}
- {id: 4, label: LOWBODY, length: 0.04344985542715014, volume: 0.07477351027178769,
  height: 0.6143018018018017}
- {id: 5, label: LEG_B, length: 0.27037075595100224, volume: 0.22100293479647826,
  height: 0.2530356443399921}
- {id: 6, label: ARM_B, length: 0.08900786413553817, volume: 0.06494832206201354,
  height: 0.6261261261261262}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
