id: syn-2424
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: LEG_A, length: 0.1958904563247383, volume: 0.21031249999999999, height: 0.48536036036036034}
- {id: 1, label: ARM_B, length: 0.16062935613809903, volume: 0.114765625, height: 0.8076737451737451}
- {id: 2, label: BODY, length: 0.06794926080823069, volume: 0.12546875, height: 0.6976351351351351}
- {id: 3, label: BODY_LEGS, length: 0.26539365728629594, volume: 0.313046875, height: 0.30405405405405406}
- {id: 4, label: HEAD, length: 0.08382651194079646, volume: 0.13828125, height: 0.9040540540540539}
- {id: 5, label: ARM_A, length: 0.16409401263031134, volume: 0.09414062499999999,
  height: 0.8646235521235524}
- {id: 6, label: UNLABELED, length: 0.026585699130900926, volume: 0.001484375, height: 0.8648648648648649}
- {id: 7, label: UNLABELED, length: 0.03563104574062743, volume: 0.0025, height: 0.8571428571428571}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
