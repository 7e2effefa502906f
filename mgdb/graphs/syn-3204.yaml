id: syn-3204
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.024704921195257485, volume: 0.0009544787077826726,
  height: 0.9871323529411764}
- {id: 1, label: ARM_B, length: 0.16148319644204515, volume: 0.09691629955947137,
  height: 0.7799688057040999}
- {id: 2, label: UNLABELED, length: 0.020364438562980633, volume: 0.0011747430249632893,
  height: 0.9420955882352942}
- {id: 3, label: LEG_B, length: 0.2054581711113259, volume: 0.2800293685756241, height: 0.2321855571496892}
- {id: 4, label: LOWBODY, length: 0.019053099739849786, volume: 0.025844346549192362,
  height: 0.6009803921568627}
- {id: 5, label: LOWBODY, length: 0.04547451410955298, volume: 0.053744493392070485,
  height: 0.544607843137255}
- {id: 6, label: BODY, length: 0.012906401142778062, volume: 0.011013215859030836,
  height: 0.6470588235294118}
- {id: 7, label: HEAD, length: 0.07586981417002078, volume: 0.1118942731277533, height: 0.7794117647058825}
- {id: 8, label: LOWBODY, length: 0.033063456711409395, volume: 0.06204111600587372,
  height: 0.5140056022408963}
- {id: 9, label: LEG_A, length: 0.21862733600600323, volume: 0.26064610866372984,
  height: 0.23507130124777173}
- {id: 10, label: ARM_A, length: 0.18299465080877675, volume: 0.09574155653450808,
  height: 0.7292609351432883}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 8]
- [3, 9]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 8]
- [6, 7]
- [6, 10]
- [7, 10]
- [8, 9]
