id: syn-4464
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_B, length: 0.16244603469929314, volume: 0.09808642757571918,
  height: 0.7427642276422765}
- {id: 1, label: BODY, length: 0.02032140682589669, volume: 0.015207198073754912,
  height: 0.8099593495934959}
- {id: 2, label: BODY_LEGS, length: 0.19116359182087947, volume: 0.46394626790013943,
  height: 0.5917174796747967}
- {id: 3, label: LEG_B, length: 0.20019480974289902, volume: 0.12330503104802941,
  height: 0.1910569105691057}
- {id: 4, label: HEAD, length: 0.07941311138628619, volume: 0.10112786719047016, height: 0.9146341463414634}
- {id: 5, label: ARM_A, length: 0.148443555737446, volume: 0.0830059561525789, height: 0.741869918699187}
- {id: 6, label: LEG_A, length: 0.1980174897872994, volume: 0.11532125205930809, height: 0.19547038327526134}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
