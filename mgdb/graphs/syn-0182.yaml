id: syn-0182
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.2888282589466661, volume: 0.25927574948055804, height: 0.24008218745060847}
- {id: 1, label: HEAD_UPARM, length: 0.10616590302532236, volume: 0.16488572276639954,
  height: 0.8680555555555556}
- {id: 2, label: BODY_ARM, length: 0.10673313737588927, volume: 0.2252894033837934,
  height: 0.5964912280701755}
- {id: 3, label: LEG_A, length: 0.2869165385954586, volume: 0.25066785396260016, height: 0.2439212065250846}
- {id: 4, label: ARM_A, length: 0.21135616205666372, volume: 0.09988127040664886,
  height: 0.7953216374269007}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
