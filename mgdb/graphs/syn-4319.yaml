id: syn-4319
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_A, length: 0.16664367467113192, volume: 0.10233578526261453,
  height: 0.71}
- {id: 1, label: LEG_A, length: 0.20052541866979082, volume: 0.09033423667570009,
  height: 0.15707236842105265}
- {id: 2, label: HEAD_UPARM, length: 0.1175681699588706, volume: 0.17408697896502773,
  height: 0.8939628482972135}
- {id: 3, label: LEG_B, length: 0.18027120185717735, volume: 0.09730287779068267,
  height: 0.1907894736842105}
- {id: 4, label: BODY_LEGS, length: 0.21161178026273667, volume: 0.45451025938830814,
  height: 0.5596217105263157}
- {id: 5, label: ARM_B, length: 0.12337975458029259, volume: 0.0814298619176668, height: 0.703216374269006}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
