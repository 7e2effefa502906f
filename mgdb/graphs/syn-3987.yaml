id: syn-3987
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_A, length: 0.17224714975009403, volume: 0.10136501516683517,
  height: 0.6903703703703704}
- {id: 1, label: BODY_ARM, length: 0.10713863080990199, volume: 0.21119817997977752,
  height: 0.6472222222222221}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.12466635222444976, volume: 0.18870070778564202,
  height: 0.879766081871345}
- {id: 3, label: LEG_A, length: 0.30279024127571247, volume: 0.2427957532861476, height: 0.2558865248226949}
- {id: 4, label: LEG_B, length: 0.29315762593984174, volume: 0.2559403437815975, height: 0.2803100775193798}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
