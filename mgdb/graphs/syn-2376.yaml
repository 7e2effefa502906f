id: syn-2376
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r+walk_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
  left_arm_pose: walk_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.18426278456306505, volume: 0.11047619047619048,
  height: 0.6876068376068376}
- {id: 1, label: LEG_B, length: 0.2514986080913088, volume: 0.23611721611721612, height: 0.40364265364265367}
- {id: 2, label: BODY, length: 0.07518708642339975, volume: 0.18146520146520148, height: 0.666951566951567}
- {id: 3, label: HEAD, length: 0.09196927788568499, volume: 0.12879120879120878, height: 0.8903133903133903}
- {id: 4, label: ARM_A, length: 0.15660805174622663, volume: 0.109010989010989, height: 0.7115384615384616}
- {id: 5, label: LEG_A, length: 0.2404741912903148, volume: 0.23413919413919412, height: 0.2701400254591743}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
