id: syn-2828
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat+knee_raised_r+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
  left_arm_pose: knee_raised_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11077251892463677, volume: 0.08916101609148873,
  height: 0.6476562499999999}
- {id: 1, label: LEG_B, length: 0.24249930322268834, volume: 0.24784940795466046,
  height: 0.24575407608695646}
- {id: 2, label: HEAD_UPARM, length: 0.08111986672798539, volume: 0.15028843234490438,
  height: 0.874080882352941}
- {id: 3, label: LOWBODY, length: 0.05765358193040834, volume: 0.05890092095941706,
  height: 0.505859375}
- {id: 4, label: BODY, length: 0.06819179214493934, volume: 0.11770063758728874, height: 0.6098958333333333}
- {id: 5, label: LEG_A, length: 0.25202616357638635, volume: 0.2458253213237527, height: 0.24473505434782603}
- {id: 6, label: ARM_A, length: 0.18773677347295534, volume: 0.09027426373848801,
  height: 0.7847222222222222}
edges:
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
