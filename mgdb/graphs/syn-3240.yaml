id: syn-3240
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LOWARM_A, length: 0.08800087159244017, volume: 0.042686397268070574,
  height: 0.5114409400123685}
- {id: 1, label: ARM_B, length: 0.06739796851107885, volume: 0.06025896414342629,
  height: 0.48209366391184577}
- {id: 2, label: ARM_A, length: 0.03344067812003495, volume: 0.04723961297666477,
  height: 0.5894660894660894}
- {id: 3, label: BODY, length: 0.05963441766433024, volume: 0.09675583380762665, height: 0.48012593467138925}
- {id: 4, label: HEAD_UPARM, length: 0.08970209834671015, volume: 0.13801935116676153,
  height: 0.7207792207792206}
- {id: 5, label: LEG_B, length: 0.24083957145322485, volume: 0.2620233352305065, height: 0.2075860647289219}
- {id: 6, label: ARM_A, length: 0.16611536897094503, volume: 0.08679567444507683,
  height: 0.8116883116883117}
- {id: 7, label: LEG_A, length: 0.2548690253412358, volume: 0.26622083096186683, height: 0.20582447855175123}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 6]
- [5, 7]
