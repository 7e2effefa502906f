id: syn-0559
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16563585939395903, volume: 0.10854661791590493,
  height: 0.8545727136431784}
- {id: 1, label: LEG_B, length: 0.24508338562778018, volume: 0.21332266910420478,
  height: 0.28272946859903386}
- {id: 2, label: HEAD, length: 0.08436830033516572, volume: 0.13402650822669104, height: 0.8903985507246378}
- {id: 3, label: BODY, length: 0.08092242085249736, volume: 0.18395795246800734, height: 0.667038275733928}
- {id: 4, label: LEG_A, length: 0.25835417439663877, volume: 0.25331352833638027,
  height: 0.27836822329575944}
- {id: 5, label: ARM_A, length: 0.16563585939395906, volume: 0.1068327239488117, height: 0.8545727136431784}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
