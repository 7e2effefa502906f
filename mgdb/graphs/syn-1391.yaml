id: syn-1391
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.18018655079926985, volume: 0.10308168483380432,
  height: 0.8295625942684764}
- {id: 1, label: LEG_B, length: 0.21379263713563856, volume: 0.24559278697348944,
  height: 0.4687304565353346}
- {id: 2, label: BODY, length: 0.07946795419923247, volume: 0.18786166061095413, height: 0.6802413273001509}
- {id: 3, label: LEG_A, length: 0.26298005534180996, volume: 0.2563584981832862, height: 0.26018099547511314}
- {id: 4, label: HEAD, length: 0.08338625172477941, volume: 0.10873368321894765, height: 0.9030448717948717}
- {id: 5, label: ARM_A, length: 0.1801865507992698, volume: 0.09837168617951823, height: 0.8295625942684764}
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
