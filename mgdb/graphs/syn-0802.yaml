id: syn-0802
topology: ARM+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+legs_together+hands_on_head+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: legs_together
  left_arm_pose: hands_on_head
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.2057480363564955, volume: 0.09231613611416026, height: 0.7500444444444444}
- {id: 1, label: BODY_LEGS, length: 0.4160527044033199, volume: 0.6863885839736553,
  height: 0.3673333333333333}
- {id: 2, label: UNLABELED, length: 0.021676640127770496, volume: 0.00867178924259056,
  height: 0.7748148148148147}
- {id: 3, label: HEAD_UPARM, length: 0.35652261911241406, volume: 0.21262349066959385,
  height: 0.8946770025839794}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
