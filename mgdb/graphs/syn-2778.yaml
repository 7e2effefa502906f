id: syn-2778
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together+arms_raised+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
  left_arm_pose: arms_raised
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.029053368125747606, volume: 0.0005112997238981491,
  height: 0.6812714776632303}
- {id: 1, label: ARM_B, length: 0.22470465695433373, volume: 0.08415993455363534,
  height: 0.7048716393774006}
- {id: 2, label: BODY_LEGS, length: 0.41319025179379165, volume: 0.7186828919112382,
  height: 0.31620029455080995}
- {id: 3, label: HEAD, length: 0.10129806959157181, volume: 0.10594130279169649, height: 0.7725894481503942}
- {id: 4, label: ARM_A, length: 0.23175365353455518, volume: 0.09070457101953164,
  height: 0.827982326951399}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
