id: syn-4152
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 600
nodes:
- {id: 0, label: ARM_B, length: 0.16849697177031245, volume: 0.07741848919898028,
  height: 0.7970787689097549}
- {id: 1, label: LEG_B, length: 0.222173101187051, volume: 0.1983094056084798, height: 0.2543637895750572}
- {id: 2, label: BODY, length: 0.02175677265614276, volume: 0.029786663088689116,
  height: 0.7816901408450704}
- {id: 3, label: HEAD, length: 0.08374705831156247, volume: 0.10854689386824098, height: 0.9014084507042254}
- {id: 4, label: LOWBODY, length: 0.10287939988584921, volume: 0.2853884341875755,
  height: 0.6403234220135627}
- {id: 5, label: LEG_A, length: 0.22126792028454598, volume: 0.20743324835636656,
  height: 0.2289018664834536}
- {id: 6, label: ARM_A, length: 0.17967877590453618, volume: 0.09311686569166777,
  height: 0.7201272149023172}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
