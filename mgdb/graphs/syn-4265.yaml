id: syn-4265
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_B, length: 0.17620751672548768, volume: 0.10594772067180198,
  height: 0.776955950032873}
- {id: 1, label: BODY_LEGS, length: 0.2302407495479638, volume: 0.5248137391084733,
  height: 0.5515130515130515}
- {id: 2, label: LEG_B, length: 0.17406335740637083, volume: 0.07917666372016667,
  height: 0.14544650751547303}
- {id: 3, label: BODY, length: 0.018941356633480972, volume: 0.014900871322136631,
  height: 0.8076923076923077}
- {id: 4, label: HEAD, length: 0.082658238760973, volume: 0.11933324914761964, height: 0.9160561660561658}
- {id: 5, label: LEG_A, length: 0.18446547286838413, volume: 0.07614597802752872,
  height: 0.1450044208664898}
- {id: 6, label: ARM_A, length: 0.13342330805733954, volume: 0.07968177800227301,
  height: 0.716931216931217}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
