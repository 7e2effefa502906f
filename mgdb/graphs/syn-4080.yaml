id: syn-4080
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_A, length: 0.20079649669788077, volume: 0.10750766087844739,
  height: 0.6673417721518987}
- {id: 1, label: LEG_B, length: 0.20272781903839535, volume: 0.06677732379979572,
  height: 0.1483544303797468}
- {id: 2, label: LEG_A, length: 0.18094339412482097, volume: 0.06537282941777323,
  height: 0.11246348588120739}
- {id: 3, label: HEAD_UPARM, length: 0.13248557467412636, volume: 0.18105209397344227,
  height: 0.8797468354430379}
- {id: 4, label: BODY_LEGS, length: 0.2830467154647765, volume: 0.5792900919305414,
  height: 0.5126582278481012}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 4]
