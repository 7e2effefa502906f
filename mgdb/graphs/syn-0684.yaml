id: syn-0684
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_l+walk_l+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_l
  left_arm_pose: walk_l
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.19222105228301564, volume: 0.10863787375415283,
  height: 0.722894265232975}
- {id: 1, label: LEG_B, length: 0.2405908107890393, volume: 0.2208194905869325, height: 0.2777777777777778}
- {id: 2, label: BODY, length: 0.08459166413056615, volume: 0.22170542635658919, height: 0.6610243055555555}
- {id: 3, label: HEAD, length: 0.07997367559777505, volume: 0.11926910299003325, height: 0.9013888888888889}
- {id: 4, label: LEG_A, length: 0.25071187382682497, volume: 0.23610188261351056,
  height: 0.26697530864197516}
- {id: 5, label: ARM_A, length: 0.15191092337277892, volume: 0.09346622369878185,
  height: 0.7130555555555556}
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
