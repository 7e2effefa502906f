id: syn-3950
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3270
nodes:
- {id: 0, label: LEG_B, length: 0.22545300297306323, volume: 0.17337792642140468,
  height: 0.2441481481481481}
- {id: 1, label: BODY, length: 0.1203843138484994, volume: 0.32481605351170567, height: 0.673939393939394}
- {id: 2, label: LEG_A, length: 0.20376433826028745, volume: 0.1854180602006689, height: 0.32}
- {id: 3, label: ARM_B, length: 0.16430228869030433, volume: 0.1026086956521739, height: 0.7774358974358974}
- {id: 4, label: ARM_A, length: 0.1779887536509612, volume: 0.09645484949832775, height: 0.8004444444444442}
- {id: 5, label: HEAD, length: 0.08026036134994048, volume: 0.11558528428093645, height: 0.918974358974359}
- {id: 6, label: UNLABELED, length: 0.02784694122694397, volume: 0.0017391304347826088,
  height: 0.7066666666666667}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
