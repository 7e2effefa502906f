id: syn-1516
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+legs_together+a_pose+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: legs_together
  left_arm_pose: a_pose
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.21586847589204958, volume: 0.09151670951156812,
  height: 0.832342954159592}
- {id: 1, label: BODY_LEGS, length: 0.4144004020132781, volume: 0.7152956298200513,
  height: 0.3704453441295546}
- {id: 2, label: UNLABELED, length: 0.02088737005123064, volume: 0.007969151670951158,
  height: 0.8040935672514619}
- {id: 3, label: HEAD, length: 0.09023662129734808, volume: 0.09961439588688946, height: 0.9138471177944861}
- {id: 4, label: ARM_A, length: 0.22227589637452325, volume: 0.08444730077120823,
  height: 0.7482769423558896}
- {id: 5, label: UNLABELED, length: 0.03633123437157043, volume: 0.0011568123393316196,
  height: 0.5815789473684209}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
