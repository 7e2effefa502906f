id: syn-1318
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.014950613216004766, volume: 0.0009301089556205155,
  height: 0.9505208333333334}
- {id: 1, label: ARM_B, length: 0.14659310961641345, volume: 0.08410842412968376,
  height: 0.7966145833333335}
- {id: 2, label: UNLABELED, length: 0.02500804816760043, volume: 0.0026574541589157587,
  height: 0.9739583333333334}
- {id: 3, label: BODY, length: 0.08856906705426211, volume: 0.21419080520861017, height: 0.537181712962963}
- {id: 4, label: LEG_B, length: 0.23115402306754776, volume: 0.24076534679776773,
  height: 0.2057291666666667}
- {id: 5, label: LEG_A, length: 0.2456142460995329, volume: 0.2523252723890513, height: 0.22585227272727282}
- {id: 6, label: HEAD, length: 0.07457605292127313, volume: 0.10709540260430508, height: 0.7129836309523809}
- {id: 7, label: ARM_A, length: 0.17353483985736556, volume: 0.09792718575604571,
  height: 0.720407196969697}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [1, 7]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [6, 7]
