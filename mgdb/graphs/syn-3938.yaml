id: syn-3938
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2910
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2910
nodes:
- {id: 0, label: BODY_LEGS, length: 0.23037109824493246, volume: 0.17372778183588994,
  height: 0.13636363636363638}
- {id: 1, label: BODY_LEGS, length: 0.2383022998202228, volume: 0.5133917701485269,
  height: 0.5966507177033492}
- {id: 2, label: BODY, length: 0.02263504933698677, volume: 0.013878743608473337,
  height: 0.8681818181818185}
- {id: 3, label: ARM_A, length: 0.17521673674628116, volume: 0.0917944971999026, height: 0.7306397306397305}
- {id: 4, label: ARM_B, length: 0.17787185494200994, volume: 0.08266374482590698,
  height: 0.7104895104895107}
- {id: 5, label: LOWBODY, length: 0.06433746290151836, volume: 0.025079133187241292,
  height: 0.790909090909091}
- {id: 6, label: HEAD, length: 0.09126549800804848, volume: 0.09946432919405891, height: 0.9342657342657343}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [4, 5]
- [4, 6]
- [5, 6]
