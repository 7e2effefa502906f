id: syn-0302
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+knee_raised_r+knee_raised_r+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: knee_raised_r
  left_arm_pose: knee_raised_r
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2807135550425129, volume: 0.24816949680635617, height: 0.44694498804087845}
- {id: 1, label: HEAD_UPARM, length: 0.10474075502053803, volume: 0.17245676896712886,
  height: 0.8969748858447488}
- {id: 2, label: BODY_ARM, length: 0.0963334174275956, volume: 0.22526873344757753,
  height: 0.684931506849315}
- {id: 3, label: LEG_A, length: 0.309793017509052, volume: 0.25751674715687806, height: 0.26900933095096274}
- {id: 4, label: ARM_A, length: 0.20841925500030153, volume: 0.09658825362205953,
  height: 0.8230593607305936}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
