id: syn-0343
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.12827579806348036, volume: 0.0995117748420448, height: 0.6346749226006192}
- {id: 1, label: LEG_B, length: 0.3267503904043445, volume: 0.25703618609994255, height: 0.24921277552856494}
- {id: 2, label: BODY_ARM, length: 0.09921608079993256, volume: 0.1859563469270534,
  height: 0.587719298245614}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.1333131857399264, volume: 0.2102240091901206,
  height: 0.8508771929824562}
- {id: 4, label: LEG_A, length: 0.3124445449923162, volume: 0.24727168294083857, height: 0.24966261808367068}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
