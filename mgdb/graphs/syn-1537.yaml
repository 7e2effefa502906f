id: syn-1537
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together+arms_raised+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
  left_arm_pose: arms_raised
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.2230854095935641, volume: 0.08969416602415832, height: 0.710764769844146}
- {id: 1, label: BODY_LEGS, length: 0.423311665687104, volume: 0.7122847597018761,
  height: 0.31633535004321517}
- {id: 2, label: UNLABELED, length: 0.018772931682888842, volume: 0.005268568491390388,
  height: 0.6853932584269663}
- {id: 3, label: HEAD, length: 0.09589183318018153, volume: 0.10280133641737342, height: 0.7752808988764043}
- {id: 4, label: ARM_A, length: 0.23893815985626157, volume: 0.08995116936520174,
  height: 0.8300561797752809}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
