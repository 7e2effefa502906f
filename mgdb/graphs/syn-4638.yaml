id: syn-4638
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 465
nodes:
- {id: 0, label: BODY_LEGS, length: 0.16620873527873364, volume: 0.3967590172503921,
  height: 0.5474581724581724}
- {id: 1, label: LEG_A, length: 0.16780347102284923, volume: 0.1267269061309835, height: 0.18162805662805664}
- {id: 2, label: BODY, length: 0.027276438339222154, volume: 0.0330072436711224, height: 0.775900900900901}
- {id: 3, label: ARM_A, length: 0.20444184701569798, volume: 0.08080053767455755,
  height: 0.760194404931247}
- {id: 4, label: LEG_B, length: 0.1540703685113228, volume: 0.11418116645508176, height: 0.17684351017684352}
- {id: 5, label: LOWBODY, length: 0.06482831837381633, volume: 0.0330072436711224,
  height: 0.6729729729729729}
- {id: 6, label: ARM_B, length: 0.1296314839008897, volume: 0.09446643267866478, height: 0.7800982800982803}
- {id: 7, label: HEAD, length: 0.08573933755746811, volume: 0.12105145246807558, height: 0.9051051051051051}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 6]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 7]
- [5, 6]
