id: syn-0762
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09675477402914892, volume: 0.1385364748527413,
  height: 0.7761689291101056}
- {id: 1, label: LEG_B, length: 0.26432475117293425, volume: 0.23334843679202538,
  height: 0.38702865761689303}
- {id: 2, label: BODY_ARM, length: 0.1275805022559087, volume: 0.2646125962845492,
  height: 0.6043572984749455}
- {id: 3, label: LEG_A, length: 0.3142733215431928, volume: 0.28296329859537833, height: 0.23721488595438175}
- {id: 4, label: ARM_A, length: 0.19706665099881532, volume: 0.08053919347530586,
  height: 0.8527903469079938}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
