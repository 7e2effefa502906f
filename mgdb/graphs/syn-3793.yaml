id: syn-3793
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1290
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1290
nodes:
- {id: 0, label: ARM_A, length: 0.1676367684215953, volume: 0.1134788189987163, height: 0.7223264540337712}
- {id: 1, label: HEAD_UPARM, length: 0.10534679761345317, volume: 0.15288831835686778,
  height: 0.8963414634146342}
- {id: 2, label: LEG_A, length: 0.21382481370206427, volume: 0.11386392811296533,
  height: 0.1951219512195122}
- {id: 3, label: BODY_LEGS, length: 0.19416728442095105, volume: 0.42041078305519897,
  height: 0.5792682926829267}
- {id: 4, label: UNLABELED, length: 0.014510021012206544, volume: 0.006675224646983312,
  height: 0.7804878048780488}
- {id: 5, label: LEG_B, length: 0.17064189216838263, volume: 0.09871630295250321,
  height: 0.23170731707317074}
- {id: 6, label: ARM_B, length: 0.1338724226613471, volume: 0.09396662387676508, height: 0.6518847006651887}
edges:
- [0, 1]
- [0, 4]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
