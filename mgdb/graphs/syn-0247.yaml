id: syn-0247
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_l+rest+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_l
  left_arm_pose: rest
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: LEG_B, length: 0.26621396403328207, volume: 0.26359169440481856,
  height: 0.26900933095096274}
- {id: 1, label: ARM_B, length: 0.1765370755632298, volume: 0.10429545094309717, height: 0.841181506849315}
- {id: 2, label: BODY, length: 0.07749375579266853, volume: 0.18830242510699005, height: 0.6852359208523591}
- {id: 3, label: HEAD, length: 0.08233212841358258, volume: 0.10952607386273579, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.23801594237652435, volume: 0.24346172135045177,
  height: 0.44381334224301155}
- {id: 5, label: ARM_A, length: 0.15940713382071278, volume: 0.0908226343319068, height: 0.7564026206075045}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
