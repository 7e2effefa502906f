id: syn-0678
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_r+arms_forward+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_r
  left_arm_pose: arms_forward
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2737315191885732, volume: 0.2379700537204252, height: 0.4506498068141905}
- {id: 1, label: BODY_ARM, length: 0.09229735554189074, volume: 0.181963652988913,
  height: 0.684931506849315}
- {id: 2, label: HEAD_UPARM, length: 0.10643623827542022, volume: 0.1986512744313636,
  height: 0.8904109589041096}
- {id: 3, label: LEG_A, length: 0.3293440554407488, volume: 0.2823179791976226, height: 0.2762091137824993}
- {id: 4, label: ARM_A, length: 0.19819083155336706, volume: 0.09909703966167561,
  height: 0.8435704816615115}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
