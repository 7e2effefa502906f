id: syn-3831
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2430
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2430
nodes:
- {id: 0, label: ARM_B, length: 0.13407539487651654, volume: 0.10695050012823801,
  height: 0.7087499999999999}
- {id: 1, label: LEG_B, length: 0.19338461766013074, volume: 0.1128494485765581, height: 0.19388888888888892}
- {id: 2, label: BODY, length: 0.014439369553955767, volume: 0.010002564760194921,
  height: 0.7875}
- {id: 3, label: HEAD, length: 0.09436898930017075, volume: 0.12592972557065915, height: 0.8999999999999999}
- {id: 4, label: BODY_LEGS, length: 0.20362447053116586, volume: 0.43639394716594,
  height: 0.5809895833333333}
- {id: 5, label: ARM_A, length: 0.1456534752281703, volume: 0.09771736342651961, height: 0.7293478260869564}
- {id: 6, label: LEG_A, length: 0.21445368284989, volume: 0.11015645037189023, height: 0.18177083333333335}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
