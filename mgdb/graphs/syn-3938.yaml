id: syn-3938
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3030
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3030
nodes:
- {id: 0, label: LEG_B, length: 0.27860594200672745, volume: 0.22848740570259557,
  height: 0.3958180484225972}
- {id: 1, label: LEG_A, length: 0.22236587389245627, volume: 0.2329625367600051, height: 0.4918864097363084}
- {id: 2, label: BODY, length: 0.07853336203587681, volume: 0.17376294591484465, height: 0.8573667711598747}
- {id: 3, label: ARM_B, length: 0.15878116331743383, volume: 0.10970464135021096,
  height: 0.8117241379310345}
- {id: 4, label: ARM_A, length: 0.17943193978328964, volume: 0.10983250223756554,
  height: 0.8503694581280788}
- {id: 5, label: HEAD, length: 0.0822817189642161, volume: 0.14524996803477816, height: 0.9896551724137931}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
