id: syn-3974
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3990
nodes:
- {id: 0, label: HEAD, length: 0.07497765104190827, volume: 0.10922600619195046, height: 0.7107645875251508}
- {id: 1, label: ARM_B, length: 0.1558838781943702, volume: 0.08321981424148606, height: 0.7549882629107981}
- {id: 2, label: ARM_A, length: 0.20956893469937543, volume: 0.09845201238390092,
  height: 0.7760977630488816}
- {id: 3, label: BODY_LEGS, length: 0.18963218519988168, volume: 0.48408668730650156,
  height: 0.42417840375586846}
- {id: 4, label: LEG_B, length: 0.18565312206875906, volume: 0.11492260061919503,
  height: 0.17047110247693054}
- {id: 5, label: LEG_A, length: 0.18428422879570522, volume: 0.11009287925696593,
  height: 0.14230208839242345}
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
