id: syn-0286
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: LEG_B, length: 0.24988487517155414, volume: 0.25422403003754696,
  height: 0.2487179487179487}
- {id: 1, label: ARM_B, length: 0.1984720611935741, volume: 0.1023153942428035, height: 0.707196029776675}
- {id: 2, label: BODY, length: 0.08648869295297201, volume: 0.19978097622027532, height: 0.631111111111111}
- {id: 3, label: HEAD, length: 0.08595278509104179, volume: 0.11623904881101378, height: 0.8836538461538461}
- {id: 4, label: LEG_A, length: 0.2336938652346776, volume: 0.23013141426783482, height: 0.24666666666666665}
- {id: 5, label: ARM_A, length: 0.14550772035618037, volume: 0.09730913642052566,
  height: 0.6755244755244755}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
