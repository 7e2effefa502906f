id: syn-0980
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.020301827481376072, volume: 0.003439085203335913,
  height: 0.5270270270270271}
- {id: 1, label: ARM_B, length: 0.14884312809291467, volume: 0.09560656865273837,
  height: 0.7004504504504504}
- {id: 2, label: UNLABELED, length: 0.020974525791794423, volume: 0.0006018399105837847,
  height: 0.5337837837837838}
- {id: 3, label: BODY, length: 0.015176568110870137, volume: 0.019688762789098098,
  height: 0.7552552552552553}
- {id: 4, label: HEAD_UPARM, length: 0.10397048578226022, volume: 0.15475883415011607,
  height: 0.8851351351351352}
- {id: 5, label: LEG_B, length: 0.2221974453023964, volume: 0.23463158799759262, height: 0.41291291291291293}
- {id: 6, label: LOWBODY, length: 0.06939530854159143, volume: 0.15045997764594618,
  height: 0.6493416493416495}
- {id: 7, label: LEG_A, length: 0.24250262540287115, volume: 0.23256813687559108,
  height: 0.27177177177177164}
- {id: 8, label: ARM_A, length: 0.1566380854939255, volume: 0.10824520677499784, height: 0.6696043869956915}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 6]
- [3, 8]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
