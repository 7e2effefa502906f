id: syn-3882
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1320
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1320
nodes:
- {id: 0, label: LEG_A, length: 0.2717412988820664, volume: 0.24854293485299833, height: 0.33345615327929246}
- {id: 1, label: LEG_B, length: 0.19507458805998615, volume: 0.21305530371713507,
  height: 0.48392752776154285}
- {id: 2, label: LOWBODY, length: 0.07606262204226849, volume: 0.17743815567931615,
  height: 0.7781201848998459}
- {id: 3, label: BODY, length: 0.01709468420859668, volume: 0.014376376117083279,
  height: 0.864406779661017}
- {id: 4, label: ARM_A, length: 0.18691510401281677, volume: 0.11591762725035618,
  height: 0.7627118644067797}
- {id: 5, label: ARM_B, length: 0.14900868566348147, volume: 0.08988472995725942,
  height: 0.797316384180791}
- {id: 6, label: HEAD, length: 0.10410301713078414, volume: 0.14078487242585155, height: 0.9551345962113656}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
