id: syn-3248
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l+arm_on_body_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.20260703854840323, volume: 0.10255241567912489,
  height: 0.8098765432098765}
- {id: 1, label: LEG_B, length: 0.29064634624302604, volume: 0.24035247645092678,
  height: 0.27195517030032396}
- {id: 2, label: BODY_ARM, length: 0.09956394849689379, volume: 0.22667882102704345,
  height: 0.6723822588020119}
- {id: 3, label: HEAD_UPARM, length: 0.10477458191898602, volume: 0.18725311455484656,
  height: 0.888888888888889}
- {id: 4, label: LEG_A, length: 0.3024080847926908, volume: 0.24316317228805837, height: 0.26724279835390946}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
