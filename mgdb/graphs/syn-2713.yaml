id: syn-2713
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18521879474458633, volume: 0.10215322984476714,
  height: 0.6906249999999999}
- {id: 1, label: LEG_B, length: 0.2569177221459319, volume: 0.256685027541312, height: 0.24490489130434773}
- {id: 2, label: BODY, length: 0.07935415925676662, volume: 0.156935403104657, height: 0.6025390625}
- {id: 3, label: HEAD_UPARM, length: 0.08819935950023944, volume: 0.14581872809213822,
  height: 0.874080882352941}
- {id: 4, label: LEG_A, length: 0.2700777733185886, volume: 0.24797195793690538, height: 0.24524456521739127}
- {id: 5, label: ARM_A, length: 0.12023219103388708, volume: 0.09043565348022034,
  height: 0.6476562499999999}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
