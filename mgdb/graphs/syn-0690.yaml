id: syn-0690
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_l+walk_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_l
  left_arm_pose: walk_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17648866291551782, volume: 0.10764119601328904,
  height: 0.8094618055555555}
- {id: 1, label: LEG_B, length: 0.2457645461786462, volume: 0.22081949058693248, height: 0.2777777777777778}
- {id: 2, label: BODY, length: 0.09037016805901166, volume: 0.22857142857142856, height: 0.667483660130719}
- {id: 3, label: HEAD, length: 0.07917985702661301, volume: 0.11550387596899224, height: 0.901851851851852}
- {id: 4, label: LEG_A, length: 0.25610325552572905, volume: 0.2361018826135105, height: 0.26697530864197516}
- {id: 5, label: ARM_A, length: 0.15209351029448218, volume: 0.09136212624584718,
  height: 0.7133333333333333}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
