id: syn-0124
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17021876760770527, volume: 0.1005814867201006, height: 0.8285140562248995}
- {id: 1, label: LEG_B, length: 0.23659192147178806, volume: 0.21813609932421812,
  height: 0.22920952101087275}
- {id: 2, label: BODY, length: 0.09778347934513008, volume: 0.22599402797422602, height: 0.5729585006693441}
- {id: 3, label: LEG_A, length: 0.24788654530194743, volume: 0.24909633820524912,
  height: 0.2252488213724462}
- {id: 4, label: HEAD, length: 0.07215217931046541, volume: 0.10686782964010688, height: 0.7823293172690765}
- {id: 5, label: ARM_A, length: 0.17536710696296384, volume: 0.09932421813609933,
  height: 0.8285140562248995}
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
