id: syn-2852
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+squat+kick_r+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: squat
  left_arm_pose: kick_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11894910630261456, volume: 0.0978315683308119, height: 0.6476562499999999}
- {id: 1, label: LEG_B, length: 0.25836162176475846, volume: 0.2640443772062532, height: 0.24558423913043476}
- {id: 2, label: BODY, length: 0.07509442370439051, volume: 0.1443267776096823, height: 0.6025390625}
- {id: 3, label: HEAD_UPARM, length: 0.08757360562101812, volume: 0.14533535047907212,
  height: 0.874080882352941}
- {id: 4, label: LEG_A, length: 0.26859169990998105, volume: 0.2506303580433686, height: 0.24456521739130432}
- {id: 5, label: ARM_A, length: 0.19142954269723728, volume: 0.0978315683308119, height: 0.7620535714285713}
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
