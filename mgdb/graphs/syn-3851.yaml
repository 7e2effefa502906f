id: syn-3851
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 300
nodes:
- {id: 0, label: BODY_LEGS, length: 0.17465409922881384, volume: 0.42617187500000003,
  height: 0.6306093528578176}
- {id: 1, label: LEG_A, length: 0.21278665050421447, volume: 0.12486979166666666,
  height: 0.1969640873750462}
- {id: 2, label: LEG_B, length: 0.18960963526482927, volume: 0.12851562500000002,
  height: 0.2474885844748858}
- {id: 3, label: ARM_A, length: 0.14704310853205363, volume: 0.09739583333333333,
  height: 0.759976176295414}
- {id: 4, label: HEAD, length: 0.09047055948080485, volume: 0.12604166666666666, height: 0.9293993677555323}
- {id: 5, label: ARM_B, length: 0.185435946989284, volume: 0.09700520833333333, height: 0.8044402456306093}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
