id: syn-1027
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.17535894058202772, volume: 0.08135002902396551,
  height: 0.6734892787524367}
- {id: 1, label: LEG_B, length: 0.2638748912846356, volume: 0.26187909445227636, height: 0.23992852501624437}
- {id: 2, label: ARM_A, length: 0.04465251358761319, volume: 0.06468198026370346,
  height: 0.7105263157894737}
- {id: 3, label: HEAD_UPARM, length: 0.09581439630260896, volume: 0.1377394477153993,
  height: 0.8851294903926483}
- {id: 4, label: BODY, length: 0.05078355456013657, volume: 0.07529645907620865, height: 0.5789473684210527}
- {id: 5, label: LEG_A, length: 0.27047429994790806, volume: 0.2738203831163447, height: 0.24719456298403675}
- {id: 6, label: ARM_B, length: 0.0990414037350698, volume: 0.10523260635210217, height: 0.6323586744639375}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
