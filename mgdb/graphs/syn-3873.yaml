id: syn-3873
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 960
nodes:
- {id: 0, label: BODY_LEGS, length: 0.4415679542256218, volume: 0.6976628543013427,
  height: 0.5148957298907646}
- {id: 1, label: ARM_A, length: 0.22642248945349822, volume: 0.09646941819990056,
  height: 0.7823200559049616}
- {id: 2, label: ARM_B, length: 0.21613168426835838, volume: 0.09211834908005968,
  height: 0.7753991291727141}
- {id: 3, label: HEAD, length: 0.11587787205252162, volume: 0.11374937841869717, height: 0.9663915094339622}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
