id: syn-4111
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 870
nodes:
- {id: 0, label: ARM_B, length: 0.1935627521645422, volume: 0.10998190171237644, height: 0.7744107744107743}
- {id: 1, label: LEG_B, length: 0.2196496180038779, volume: 0.2450229709035222, height: 0.26612466124661255}
- {id: 2, label: LOWBODY, length: 0.07092158377834858, volume: 0.17332590839482112,
  height: 0.6133333333333334}
- {id: 3, label: HEAD, length: 0.09714759396639507, volume: 0.12640957817068077, height: 0.8592592592592592}
- {id: 4, label: BODY, length: 0.021242252531461725, volume: 0.03034943616873173,
  height: 0.7255555555555554}
- {id: 5, label: LEG_A, length: 0.2357125102322208, volume: 0.24641514687456495, height: 0.27695906432748524}
- {id: 6, label: ARM_A, length: 0.16176368932315383, volume: 0.06849505777530279,
  height: 0.8538461538461538}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
