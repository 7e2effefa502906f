id: syn-3953
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3360
nodes:
- {id: 0, label: LEG_B, length: 0.23063842813917765, volume: 0.1634186727805375, height: 0.22468354430379744}
- {id: 1, label: ARM_B, length: 0.12280414731754605, volume: 0.0834288625652783, height: 0.6588607594936708}
- {id: 2, label: BODY_LEGS, length: 0.12102224822112488, volume: 0.29639536364794294,
  height: 0.5886075949367088}
- {id: 3, label: LEG_A, length: 0.2224738769525729, volume: 0.14978983568972104, height: 0.2107594936708861}
- {id: 4, label: BODY, length: 0.03005903237159999, volume: 0.039103298942809825,
  height: 0.7531645569620252}
- {id: 5, label: HEAD_UPARM, length: 0.12046470835039129, volume: 0.1765380206343141,
  height: 0.8822784810126583}
- {id: 6, label: ARM_A, length: 0.1525375586475874, volume: 0.09132594573939624, height: 0.6896390060947022}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
