id: syn-0689
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together+walk_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
  left_arm_pose: walk_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.2422592606414773, volume: 0.10381913959613698, height: 0.8227480282274803}
- {id: 1, label: BODY_LEGS, length: 0.4086402548126987, volume: 0.6781167690956981,
  height: 0.37055955421407005}
- {id: 2, label: UNLABELED, length: 0.017353942797514437, volume: 0.009328358208955227,
  height: 0.7808219178082191}
- {id: 3, label: HEAD, length: 0.10923184105963203, volume: 0.12082967515364357, height: 0.8972602739726028}
- {id: 4, label: ARM_A, length: 0.22251470068867746, volume: 0.0879060579455663, height: 0.6971624266144814}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
