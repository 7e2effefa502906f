id: syn-3125
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+legs_together+a_pose+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: legs_together
  left_arm_pose: a_pose
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.23697350097857506, volume: 0.10423209211903695,
  height: 0.8221544715447155}
- {id: 1, label: BODY_LEGS, length: 0.3958923305782638, volume: 0.6734709137131748,
  height: 0.37250554323725055}
- {id: 2, label: UNLABELED, length: 0.019792950554331553, volume: 0.00680424704650815,
  height: 0.7818428184281843}
- {id: 3, label: HEAD, length: 0.11256618537009444, volume: 0.11926125317780768, height: 0.9019607843137256}
- {id: 4, label: ARM_A, length: 0.23477503251873508, volume: 0.09623149394347241,
  height: 0.7402184959349594}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
