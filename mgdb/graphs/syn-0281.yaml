id: syn-0281
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_l+walk_r+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_l
  left_arm_pose: walk_r
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17009058836287222, volume: 0.09927097874980612,
  height: 0.7427884615384616}
- {id: 1, label: LEG_B, length: 0.2589403823581854, volume: 0.25003877772607414, height: 0.27116402116402116}
- {id: 2, label: BODY, length: 0.0888497939953131, volume: 0.2081588335659997, height: 0.6610243055555555}
- {id: 3, label: LEG_A, length: 0.2613900203173534, volume: 0.23545835272219637, height: 0.2537037037037036}
- {id: 4, label: HEAD, length: 0.08186111393715832, volume: 0.10919807662478671, height: 0.9013888888888889}
- {id: 5, label: ARM_A, length: 0.13886810102911745, volume: 0.09787498061113696,
  height: 0.7139550264550265}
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
