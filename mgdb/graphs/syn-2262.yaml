id: syn-2262
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.23710975651113267, volume: 0.10283246724731024,
  height: 0.6650273224043716}
- {id: 1, label: LEG_B, length: 0.2794051479516771, volume: 0.28192929810436945, height: 0.27753810756399194}
- {id: 2, label: BODY_ARM, length: 0.08331100327210172, volume: 0.16211666544682718,
  height: 0.6139734582357533}
- {id: 3, label: HEAD_UPARM, length: 0.12543684066613847, volume: 0.18465929883627313,
  height: 0.8606557377049181}
- {id: 4, label: LEG_A, length: 0.27473725159894996, volume: 0.2684622703652199, height: 0.26836672738312084}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
