id: syn-1177
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together+squat+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
  left_arm_pose: squat
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.2189763200632806, volume: 0.0991316931982634, height: 0.7607142857142859}
- {id: 1, label: BODY, length: 0.02510218875604125, volume: 0.018994211287988425,
  height: 0.7773809523809523}
- {id: 2, label: HEAD, length: 0.11260465463705588, volume: 0.12735166425470335, height: 0.9}
- {id: 3, label: BODY_LEGS, length: 0.3708710278048759, volume: 0.6438133140376268,
  height: 0.36472663139329803}
- {id: 4, label: ARM_A, length: 0.2724458087387463, volume: 0.11070911722141825, height: 0.8448773448773449}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
