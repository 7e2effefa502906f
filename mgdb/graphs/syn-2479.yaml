id: syn-2479
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.22333344134055885, volume: 0.10697458870780877,
  height: 0.8301033591731266}
- {id: 1, label: LEG_B, length: 0.23331407175166616, volume: 0.2429906542056075, height: 0.4242248062015504}
- {id: 2, label: ARM_A, length: 0.03961344941336831, volume: 0.06773769985324787,
  height: 0.6744186046511628}
- {id: 3, label: BODY, length: 0.06178157529674468, volume: 0.09368965783579208, height: 0.5806906272022551}
- {id: 4, label: HEAD_UPARM, length: 0.0970386825615879, volume: 0.1732447671275199,
  height: 0.808139534883721}
- {id: 5, label: LEG_A, length: 0.26091487603118774, volume: 0.24963311964161586,
  height: 0.24501072076529765}
- {id: 6, label: LOWARM_A, length: 0.08400390360488622, volume: 0.06572951262840813,
  height: 0.6461794019933554}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
