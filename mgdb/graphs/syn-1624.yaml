id: syn-1624
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2676550339380441, volume: 0.22676529926025554,
  height: 0.7566307421845142}
- {id: 1, label: LOWBODY, length: 0.07136603025037434, volume: 0.17592468056489574,
  height: 0.5786516853932584}
- {id: 2, label: BODY, length: 0.01838390916384853, volume: 0.027034297242770677,
  height: 0.6788389513108614}
- {id: 3, label: LEG_B, length: 0.22496884899151667, volume: 0.23765971755211834,
  height: 0.3455992509363296}
- {id: 4, label: ARM_A, length: 0.17015726983324447, volume: 0.07451244115669133,
  height: 0.8576779026217227}
- {id: 5, label: LEG_A, length: 0.24746890782297198, volume: 0.2581035642232683, height: 0.22254681647940075}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 5]
