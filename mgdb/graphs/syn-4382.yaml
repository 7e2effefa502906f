id: syn-4382
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1350
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1350
nodes:
- {id: 0, label: HEAD, length: 0.08403371985325797, volume: 0.13424017587249246, height: 0.8006400602409639}
- {id: 1, label: ARM_A, length: 0.18338061944545717, volume: 0.10332508931025007,
  height: 0.780120481927711}
- {id: 2, label: ARM_B, length: 0.15598967484000256, volume: 0.08642484198955756,
  height: 0.8606348470806302}
- {id: 3, label: BODY, length: 0.08313873530305332, volume: 0.1912613355317395, height: 0.5973268072289157}
- {id: 4, label: LEG_A, length: 0.24193455593575036, volume: 0.23110744710085188,
  height: 0.24230254350736274}
- {id: 5, label: LEG_B, length: 0.2515226946224786, volume: 0.25364111019510854, height: 0.24751178627553685}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
