id: syn-3890
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1470
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1470
nodes:
- {id: 0, label: ARM_B, length: 0.12679203432673322, volume: 0.0884886452623336, height: 0.7327409432672589}
- {id: 1, label: LEG_B, length: 0.19970173217004047, volume: 0.11119812059514488,
  height: 0.18575364029909486}
- {id: 2, label: BODY_LEGS, length: 0.1807280673459794, volume: 0.418559122944401,
  height: 0.5783549783549783}
- {id: 3, label: LEG_A, length: 0.19549352448695756, volume: 0.11498303315061344,
  height: 0.17838044308632547}
- {id: 4, label: HEAD_UPARM, length: 0.10646457831408228, volume: 0.1560950143565649,
  height: 0.8953399541634834}
- {id: 5, label: ARM_A, length: 0.19082006335620705, volume: 0.11067606369094232,
  height: 0.7564935064935063}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
