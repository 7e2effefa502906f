id: syn-2851
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+knee_raised_r+kick_r+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: knee_raised_r
  left_arm_pose: kick_r
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.26898755952570813, volume: 0.2520919394131978, height: 0.45883065213630836}
- {id: 1, label: HEAD_UPARM, length: 0.09006237799412502, volume: 0.16926173074886136,
  height: 0.9024390243902439}
- {id: 2, label: BODY_ARM, length: 0.10409055539201321, volume: 0.23217879461921406,
  height: 0.7007678410117435}
- {id: 3, label: ARM_A, length: 0.2327991652016895, volume: 0.09289270204427498, height: 0.8060975609756097}
- {id: 4, label: LEG_A, length: 0.3040603418864642, volume: 0.25357483317445184, height: 0.2706703482129161}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
