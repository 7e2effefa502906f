id: syn-4378
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 960
nodes:
- {id: 0, label: ARM_B, length: 0.13930251792858725, volume: 0.08765243902439025,
  height: 0.7335744424352018}
- {id: 1, label: ARM_A, length: 0.1697977647535578, volume: 0.10607215447154472, height: 0.8037974683544304}
- {id: 2, label: BODY_LEGS, length: 0.15281326741476267, volume: 0.3924034552845529,
  height: 0.6393911995177819}
- {id: 3, label: HEAD, length: 0.08127033233462072, volume: 0.11039126016260165, height: 0.9168173598553345}
- {id: 4, label: LEG_A, length: 0.2193217994021795, volume: 0.14710365853658539, height: 0.21181434599156118}
- {id: 5, label: LEG_B, length: 0.23749431816629205, volume: 0.1563770325203252, height: 0.21276371308016873}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
