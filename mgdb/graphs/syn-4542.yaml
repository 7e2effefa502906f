id: syn-4542
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 195
nodes:
- {id: 0, label: HEAD, length: 0.08566039620932456, volume: 0.14177362893815637, height: 0.3757575757575758}
- {id: 1, label: ARM_A, length: 0.25020885451842934, volume: 0.14050952936600547,
  height: 0.2885714285714286}
- {id: 2, label: LEG_A, length: 0.03495673238275488, volume: 0.028004667444574097,
  height: 0.49272727272727285}
- {id: 3, label: ARM_B, length: 0.16610614237723115, volume: 0.08401400233372229,
  height: 0.22727272727272727}
- {id: 4, label: BODY_LEGS, length: 0.28052410513218196, volume: 0.45556203811746404,
  height: 0.821867321867322}
- {id: 5, label: LEG_B, length: 0.18254376938007813, volume: 0.1501361338000778, height: 0.2912457912457913}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
