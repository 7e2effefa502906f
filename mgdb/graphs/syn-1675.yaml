id: syn-1675
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.26626532086071764, volume: 0.22538963633941658,
  height: 0.8775510204081634}
- {id: 1, label: LEG_B, length: 0.23684958192455885, volume: 0.23471426668442788,
  height: 0.24999999999999997}
- {id: 2, label: BODY, length: 0.08009192594103819, volume: 0.19088850406287466, height: 0.6119281045751633}
- {id: 3, label: LOWBODY, length: 0.015801828637391876, volume: 0.02224590382309844,
  height: 0.4895833333333334}
- {id: 4, label: ARM_A, length: 0.1879022460063037, volume: 0.1412015452244572, height: 0.6822390572390573}
- {id: 5, label: LEG_A, length: 0.21308909662998976, volume: 0.18556014386572534,
  height: 0.26626016260162605}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
