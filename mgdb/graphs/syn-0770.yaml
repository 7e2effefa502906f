id: syn-0770
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r+arm_on_body_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.18204563671128574, volume: 0.09576467986287737,
  height: 0.7119482496194824}
- {id: 1, label: LEG_B, length: 0.2920626948764434, volume: 0.2534557116001327, height: 0.4072338380197068}
- {id: 2, label: HEAD_UPARM, length: 0.09796333130956741, volume: 0.15282538980426852,
  height: 0.9035007610350076}
- {id: 3, label: BODY_ARM, length: 0.10984827773581123, volume: 0.267942054627889,
  height: 0.684931506849315}
- {id: 4, label: LEG_A, length: 0.3180800593668923, volume: 0.23001216410483247, height: 0.25660115147905493}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
