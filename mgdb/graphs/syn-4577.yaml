id: syn-4577
topology: ARM+BODY+BODY_UPARM+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1995
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1995
nodes:
- {id: 0, label: LEG_B, length: 0.2783326738746442, volume: 0.22259507829977626, height: 0.25946843853820595}
- {id: 1, label: BODY, length: 0.024469739995593275, volume: 0.03157804164515574,
  height: 0.5785714285714285}
- {id: 2, label: LEG_A, length: 0.2729670651909131, volume: 0.207967647564963, height: 0.26632653061224487}
- {id: 3, label: BODY_UPARM, length: 0.08113313209357252, volume: 0.13543279986233006,
  height: 0.6857142857142857}
- {id: 4, label: LOWARM_A, length: 0.1486596257922687, volume: 0.09826191705386336,
  height: 0.6081632653061225}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.10755770020722544, volume: 0.21536740664257442,
  height: 0.8857142857142858}
- {id: 6, label: ARM_A, length: 0.08688006284578262, volume: 0.08879710893133712,
  height: 0.7357142857142854}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
