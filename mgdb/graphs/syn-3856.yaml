id: syn-3856
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 450
nodes:
- {id: 0, label: LEG_B, length: 0.16480746472287994, volume: 0.16239648033126294,
  height: 0.34615384615384615}
- {id: 1, label: LOWBODY, length: 0.0977670389171457, volume: 0.27419772256728775,
  height: 0.6886877828054299}
- {id: 2, label: LEG_A, length: 0.20054435574227536, volume: 0.19927536231884058,
  height: 0.3322115384615384}
- {id: 3, label: LEG_A, length: 0.06204524237711039, volume: 0.026915113871635612,
  height: 0.04260355029585801}
- {id: 4, label: BODY, length: 0.02165888582911796, volume: 0.03636128364389234, height: 0.8076923076923077}
- {id: 5, label: ARM_A, length: 0.18494284205315104, volume: 0.10377846790890269,
  height: 0.7588089330024814}
- {id: 6, label: ARM_B, length: 0.18973162553124492, volume: 0.08423913043478261,
  height: 0.6982630272952854}
- {id: 7, label: HEAD, length: 0.0785025448270747, volume: 0.11283643892339544, height: 0.9087912087912087}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
