id: syn-0308
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.18681518738260258, volume: 0.10431324564086877,
  height: 0.8415898617511522}
- {id: 1, label: LEG_B, length: 0.23757686302825207, volume: 0.25619455490975834,
  height: 0.24436936936936932}
- {id: 2, label: HEAD, length: 0.08388425894313153, volume: 0.11287855613337414, height: 0.8392857142857143}
- {id: 3, label: BODY, length: 0.06523491268629313, volume: 0.17008259406546344, height: 0.5793650793650793}
- {id: 4, label: UNLABELED, length: 0.013456591768892197, volume: 0.004129703273172225,
  height: 0.6964285714285714}
- {id: 5, label: LEG_A, length: 0.23596959467914103, volume: 0.2627714897522178, height: 0.2492167919799498}
- {id: 6, label: ARM_A, length: 0.17706259151168754, volume: 0.08962985622514533,
  height: 0.7809523809523814}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 6]
