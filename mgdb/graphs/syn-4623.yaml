id: syn-4623
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2265
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2265
nodes:
- {id: 0, label: ARM_A, length: 0.20800362638028774, volume: 0.12200177672490377,
  height: 0.809487951807229}
- {id: 1, label: BODY_LEGS, length: 0.18980576531188673, volume: 0.4025762511104531,
  height: 0.6325301204819276}
- {id: 2, label: HEAD_UPARM, length: 0.10910231425539207, volume: 0.186334024281907,
  height: 0.9036144578313253}
- {id: 3, label: LEG_A, length: 0.25048141802956536, volume: 0.14339650577435595,
  height: 0.2131382673551348}
- {id: 4, label: LEG_B, length: 0.24260687602286804, volume: 0.1456914421083802, height: 0.23684210526315794}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
