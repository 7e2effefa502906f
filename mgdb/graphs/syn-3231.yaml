id: syn-3231
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+lunge_l+lunge_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: lunge_l
  left_arm_pose: lunge_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.1875043222630343, volume: 0.16564648983601601, height: 0.7085835835835835}
- {id: 1, label: LEG_B, length: 0.2282550319433576, volume: 0.2048666213254742, height: 0.24753823591032892}
- {id: 2, label: UNLABELED, length: 0.014518002809809066, volume: 0.006952316179248848,
  height: 0.5255255255255254}
- {id: 3, label: BODY, length: 0.06902363668627098, volume: 0.1632282929041034, height: 0.6494435612082671}
- {id: 4, label: HEAD, length: 0.07991092135155005, volume: 0.11886949293433084, height: 0.8910969793322733}
- {id: 5, label: LEG_A, length: 0.21996220881566522, volume: 0.24363334089019878,
  height: 0.27602070155261654}
- {id: 6, label: ARM_A, length: 0.17399243920773602, volume: 0.09612332804352754,
  height: 0.8664092664092664}
- {id: 7, label: UNLABELED, length: 0.012819996507754146, volume: 0.0004534119247336205,
  height: 0.9189189189189189}
- {id: 8, label: UNLABELED, length: 0.014013440414822451, volume: 0.00022670596236681024,
  height: 0.9087837837837837}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
