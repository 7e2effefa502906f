id: syn-2522
topology: ARM+BODY+BODY_LEGS+HEAD+LEG/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+legs_together+hands_on_hips+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: legs_together
  left_arm_pose: hands_on_hips
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.24023056577839502, volume: 0.1088630529971312, height: 0.7457059069962296}
- {id: 1, label: BODY, length: 0.09995754342321449, volume: 0.18058281745432583, height: 0.6566558441558441}
- {id: 2, label: HEAD, length: 0.11701424710371312, volume: 0.12532085157783482, height: 0.8888888888888888}
- {id: 3, label: BODY_LEGS, length: 0.2814066582132993, volume: 0.3986863958930998,
  height: 0.25595238095238104}
- {id: 4, label: LEG_A, length: 0.2613909854813781, volume: 0.18654688207760833, height: 0.7168831168831169}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 4]
