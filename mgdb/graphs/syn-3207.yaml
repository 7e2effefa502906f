id: syn-3207
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together+squat+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
  left_arm_pose: squat
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.20818959118989933, volume: 0.08146003200487692,
  height: 0.7601742207703823}
- {id: 1, label: BODY, length: 0.037523093261633236, volume: 0.0409967233102187, height: 0.779887482419128}
- {id: 2, label: HEAD, length: 0.09076685831263341, volume: 0.11399832355406538, height: 0.9111111111111112}
- {id: 3, label: BODY_LEGS, length: 0.34654646959076685, volume: 0.6452030785643526,
  height: 0.36137198856676195}
- {id: 4, label: ARM_A, length: 0.236001306631918, volume: 0.11384591937819097, height: 0.8484528832630098}
- {id: 5, label: UNLABELED, length: 0.025750449334097078, volume: 0.0010668292311209325,
  height: 0.8544303797468354}
- {id: 6, label: UNLABELED, length: 0.030684816543580018, volume: 0.0012192334069953516,
  height: 0.8556962025316456}
- {id: 7, label: UNLABELED, length: 0.02453741513547194, volume: 0.0022098605501790747,
  height: 0.8575949367088607}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 7]
- [5, 7]
- [6, 7]
