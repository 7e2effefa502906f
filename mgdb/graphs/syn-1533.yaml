id: syn-1533
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l+arms_raised+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
  left_arm_pose: arms_raised
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1885711186047808, volume: 0.09316005471956222, height: 0.7265917602996255}
- {id: 1, label: LEG_B, length: 0.25675138479834597, volume: 0.2648426812585499, height: 0.2280237937871778}
- {id: 2, label: BODY, length: 0.06957739087753662, volume: 0.18385772913816686, height: 0.5898876404494382}
- {id: 3, label: UNLABELED, length: 0.013830108585411926, volume: 0.0057455540355677145,
  height: 0.6853932584269663}
- {id: 4, label: HEAD, length: 0.08447408086092575, volume: 0.11299589603283172, height: 0.7865168539325842}
- {id: 5, label: LEG_A, length: 0.21194686135648153, volume: 0.24719562243502047,
  height: 0.4107974787613045}
- {id: 6, label: ARM_A, length: 0.1748490549165175, volume: 0.09220246238030094, height: 0.8336353751359188}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
