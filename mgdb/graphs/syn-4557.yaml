id: syn-4557
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 375
nodes:
- {id: 0, label: ARM_B, length: 0.21641042402930866, volume: 0.11245660089762045,
  height: 0.7609827898550726}
- {id: 1, label: HEAD, length: 0.07764417529634565, volume: 0.11694470319248032, height: 0.9050207039337476}
- {id: 2, label: BODY_LEGS, length: 0.15170346318167371, volume: 0.37657718689135405,
  height: 0.6092270531400966}
- {id: 3, label: LEG_B, length: 0.19444983086767822, volume: 0.14336522990939116,
  height: 0.20414523920835287}
- {id: 4, label: ARM_A, length: 0.16062124245153642, volume: 0.09179439410619018,
  height: 0.7913372859025034}
- {id: 5, label: LEG_A, length: 0.19917086417345742, volume: 0.15886188500296383,
  height: 0.23221722472097284}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
