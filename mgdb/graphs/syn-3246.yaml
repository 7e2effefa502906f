id: syn-3246
topology: ARM+BODY_LEGS+HEAD_UPARMS_BODY/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+legs_together+arm_on_body_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: arm_on_body_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_A, length: 0.3066792181199593, volume: 0.10117611580217128, height: 0.8221544715447155}
- {id: 1, label: BODY_LEGS, length: 0.5227106236656068, volume: 0.6998642943305187,
  height: 0.37250554323725055}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.17061015821443382, volume: 0.19895958986731,
  height: 0.8841463414634146}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
