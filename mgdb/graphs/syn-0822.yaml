id: syn-0822
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2724479717095461, volume: 0.2626348065130049, height: 0.2579421526789948}
- {id: 1, label: BODY_ARM, length: 0.10639671375367488, volume: 0.22277437090293933,
  height: 0.6052631578947368}
- {id: 2, label: HEAD_UPARM, length: 0.10512547018296992, volume: 0.1521463311482343,
  height: 0.868421052631579}
- {id: 3, label: LOWARM_A, length: 0.03191859568525156, volume: 0.03383379149925989,
  height: 0.4526315789473684}
- {id: 4, label: ARM_A, length: 0.24331501786415977, volume: 0.13681539437513218,
  height: 0.6677985285795133}
- {id: 5, label: LEG_A, length: 0.24079623080439772, volume: 0.19179530556142949,
  height: 0.24045407636738908}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
