id: syn-2378
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose+walk_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
  left_arm_pose: walk_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.026608034019923073, volume: 0.0014234342223554092,
  height: 0.9588744588744588}
- {id: 1, label: ARM_B, length: 0.16874392249752498, volume: 0.10780641294575966,
  height: 0.8883928571428571}
- {id: 2, label: UNLABELED, length: 0.020872256387975262, volume: 0.0008240934971531315,
  height: 0.9714285714285714}
- {id: 3, label: LEG_B, length: 0.23273863580095328, volume: 0.2431075816601738, height: 0.2683982683982684}
- {id: 4, label: LOWBODY, length: 0.06014124237103643, volume: 0.16893916691639196,
  height: 0.6623376623376622}
- {id: 5, label: BODY, length: 0.011471555263895598, volume: 0.013185495954450104,
  height: 0.7662337662337662}
- {id: 6, label: HEAD, length: 0.08941335062410867, volume: 0.13155528918189993, height: 0.8954203691045793}
- {id: 7, label: LEG_A, length: 0.23273863580095328, volume: 0.23673958645489962,
  height: 0.2683982683982684}
- {id: 8, label: ARM_A, length: 0.1572723672336294, volume: 0.09641893916691639, height: 0.6744588744588743}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
