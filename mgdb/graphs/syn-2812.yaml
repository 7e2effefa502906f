id: syn-2812
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.185053454386369, volume: 0.10212853049529266, height: 0.7987891737891739}
- {id: 1, label: LEG_B, length: 0.22954029108252202, volume: 0.2534793286942284, height: 0.2184480676328502}
- {id: 2, label: LOWBODY, length: 0.0526474966021278, volume: 0.05085959885386818,
  height: 0.4577020202020202}
- {id: 3, label: BODY, length: 0.06224345142096443, volume: 0.13681948424068766, height: 0.5412037037037036}
- {id: 4, label: UNLABELED, length: 0.011125727968180829, volume: 0.002967662709783053,
  height: 0.6527777777777778}
- {id: 5, label: HEAD, length: 0.07559212265302497, volume: 0.11123618501841995, height: 0.7777777777777777}
- {id: 6, label: LEG_A, length: 0.24105849223770195, volume: 0.24252967662709782,
  height: 0.2178442028985507}
- {id: 7, label: ARM_A, length: 0.142738963649109, volume: 0.09997953336062218, height: 0.5843621399176955}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
