id: syn-3611
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l+knee_raised_r+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.15948042539576957, volume: 0.11469341453221088,
  height: 0.6706666666666665}
- {id: 1, label: LEG_B, length: 0.248169320616085, volume: 0.2392978685294644, height: 0.2565925925925926}
- {id: 2, label: BODY, length: 0.073261456978319, volume: 0.17290584512508209, height: 0.6208333333333332}
- {id: 3, label: HEAD, length: 0.09597562208185839, volume: 0.13278404680876468, height: 0.8726666666666665}
- {id: 4, label: LEG_A, length: 0.23811734417528022, volume: 0.23893963818735445,
  height: 0.2763888888888889}
- {id: 5, label: ARM_A, length: 0.18499583075268788, volume: 0.1013791868171234, height: 0.7970370370370371}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
