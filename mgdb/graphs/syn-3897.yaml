id: syn-3897
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1680
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1680
nodes:
- {id: 0, label: ARM_B, length: 0.16689264593402564, volume: 0.09440104166666667,
  height: 0.8334920634920636}
- {id: 1, label: BODY_LEGS, length: 0.22451180197520285, volume: 0.13932291666666669,
  height: 0.12581196581196577}
- {id: 2, label: LEG_A, length: 0.046997402743874, volume: 0.016276041666666668, height: 0.25333333333333335}
- {id: 3, label: BODY_LEGS, length: 0.18465132727646064, volume: 0.4975260416666667,
  height: 0.5399999999999999}
- {id: 4, label: HEAD, length: 0.08253138854260321, volume: 0.12005208333333334, height: 0.8991666666666666}
- {id: 5, label: ARM_A, length: 0.19158856402112576, volume: 0.08736979166666667,
  height: 0.8691666666666666}
- {id: 6, label: LEG_B, length: 0.055114735541095215, volume: 0.041796875000000004,
  height: 0.264}
- {id: 7, label: UNLABELED, length: 0.024906823574754693, volume: 0.0018229166666666667,
  height: 0.8595555555555556}
- {id: 8, label: UNLABELED, length: 0.02280531039085817, volume: 0.0014322916666666666,
  height: 0.8811111111111108}
edges:
- [0, 3]
- [0, 4]
- [0, 5]
- [0, 7]
- [0, 8]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [7, 8]
