id: syn-3216
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together+squat+head_on_shoulder_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
  left_arm_pose: squat
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.25106735064706026, volume: 0.11766048068147247,
  height: 0.7867575462512171}
- {id: 1, label: HEAD, length: 0.10208925605362536, volume: 0.11948585336172803, height: 0.8924050632911391}
- {id: 2, label: BODY_LEGS, length: 0.3376172737116792, volume: 0.6492242166108915,
  height: 0.36137198856676195}
- {id: 3, label: BODY, length: 0.01821257088291956, volume: 0.023958016428354125,
  height: 0.7658227848101266}
- {id: 4, label: ARM_A, length: 0.21202010155049422, volume: 0.08518405841192576,
  height: 0.8565400843881856}
- {id: 5, label: UNLABELED, length: 0.025121025180580826, volume: 0.0010648007301490721,
  height: 0.8544303797468354}
- {id: 6, label: UNLABELED, length: 0.029934780517871934, volume: 0.001216915120170368,
  height: 0.8556962025316456}
- {id: 7, label: UNLABELED, length: 0.023937641455768786, volume: 0.002205658655308792,
  height: 0.8575949367088607}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
- [4, 5]
- [4, 7]
- [5, 7]
- [6, 7]
