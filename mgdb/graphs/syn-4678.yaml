id: syn-4678
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 285
nodes:
- {id: 0, label: BODY, length: 0.07475245326910239, volume: 0.03756821043794599, height: 0.7165963431786216}
- {id: 1, label: LOWARM_A, length: 0.08748354274213484, volume: 0.020777948789701975,
  height: 0.6087201125175808}
- {id: 2, label: ARM_A, length: 0.07458797745024892, volume: 0.06450258849867078,
  height: 0.7640646976090013}
- {id: 3, label: BODY_LEGS, length: 0.1788364571790168, volume: 0.38673569329788726,
  height: 0.5949367088607596}
- {id: 4, label: UNLABELED, length: 0.02317161933192014, volume: 0.00965440044774031,
  height: 0.7911392405063291}
- {id: 5, label: HEAD, length: 0.09463260395681444, volume: 0.14103819784524976, height: 0.9002233804914372}
- {id: 6, label: ARM_B, length: 0.0669486322985967, volume: 0.0916468448299986, height: 0.8344693281402144}
- {id: 7, label: LEG_A, length: 0.2108386936567122, volume: 0.12662655659717365, height: 0.1868754163890739}
- {id: 8, label: LEG_B, length: 0.18874802011545366, volume: 0.12144955925563175,
  height: 0.23306031273268799}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [7, 8]
