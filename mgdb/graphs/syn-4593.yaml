id: syn-4593
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_B, length: 0.15474213747311566, volume: 0.09480202337345195,
  height: 0.8143459915611815}
- {id: 1, label: BODY, length: 0.01781471273149378, volume: 0.014477585906157336,
  height: 0.7848101265822784}
- {id: 2, label: HEAD, length: 0.09459437216555355, volume: 0.12497819640676786, height: 0.9045358649789029}
- {id: 3, label: BODY_LEGS, length: 0.19832949140340025, volume: 0.48665620094191525,
  height: 0.544544906570223}
- {id: 4, label: BODY_LEGS, length: 0.28808676994615173, volume: 0.11564625850340136,
  height: 0.1331751054852321}
- {id: 5, label: ARM_A, length: 0.159081214826336, volume: 0.11128553985696844, height: 0.8120604781997187}
- {id: 6, label: LEG_A, length: 0.05830683887767948, volume: 0.047444618873190306,
  height: 0.2721518987341772}
- {id: 7, label: UNLABELED, length: 0.029044462576269615, volume: 0.004709576138147567,
  height: 0.189873417721519}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [6, 7]
