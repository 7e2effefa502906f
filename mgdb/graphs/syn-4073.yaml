id: syn-4073
topology: ARM+BODY_LEGS+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_A, length: 0.1186362142288879, volume: 0.08939942564614808, height: 0.6043859649122806}
- {id: 1, label: LEG_B, length: 0.31167783717892694, volume: 0.17055812211262328,
  height: 0.24013157894736847}
- {id: 2, label: BODY_LEGS, length: 0.08113719260216087, volume: 0.18479210887751277,
  height: 0.5526315789473684}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.19802310268778037, volume: 0.3594705955799725,
  height: 0.8157894736842106}
- {id: 4, label: LEG_A, length: 0.29052565330224395, volume: 0.19577974778374327,
  height: 0.21907894736842107}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
