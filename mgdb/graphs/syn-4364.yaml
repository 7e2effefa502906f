id: syn-4364
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 540
nodes:
- {id: 0, label: LEG_A, length: 0.2161908566414731, volume: 0.1685969992103185, height: 0.19708438463694983}
- {id: 1, label: LEG_B, length: 0.224465745822154, volume: 0.18241642537509872, height: 0.19239189928845102}
- {id: 2, label: ARM_B, length: 0.17872205113136466, volume: 0.0931824164253751, height: 0.8424329501915708}
- {id: 3, label: BODY, length: 0.12476131802512781, volume: 0.32705975256646486, height: 0.5574712643678161}
- {id: 4, label: ARM_A, length: 0.16104038750389002, volume: 0.11160831797841538,
  height: 0.7970669837495045}
- {id: 5, label: UNLABELED, length: 0.01525567460994283, volume: 0.00631745196104238,
  height: 0.7024265644955301}
- {id: 6, label: HEAD, length: 0.07956396626604752, volume: 0.11081863648328509, height: 0.8040868454661557}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
