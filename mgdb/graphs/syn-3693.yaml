id: syn-3693
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2803505393027738, volume: 0.2274539113104136, height: 0.45469683612498774}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.161302332436909, volume: 0.28624813153961143,
  height: 0.8612784471218206}
- {id: 2, label: BODY_ARM, length: 0.08796153337980647, volume: 0.12381664175386149,
  height: 0.6516064257028114}
- {id: 3, label: LEG_A, length: 0.3489531891940737, volume: 0.27696811160936724, height: 0.2725517454433117}
- {id: 4, label: ARM_A, length: 0.12143240568643707, volume: 0.0855132037867464, height: 0.7141507205291755}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
