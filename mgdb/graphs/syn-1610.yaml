id: syn-1610
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+legs_together+lunge_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: legs_together
  left_arm_pose: lunge_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.2175730856325837, volume: 0.09107303877366998, height: 0.7716165413533834}
- {id: 1, label: BODY_LEGS, length: 0.4073295664532453, volume: 0.717119670230581,
  height: 0.3704453441295546}
- {id: 2, label: UNLABELED, length: 0.01785566070084177, volume: 0.008115419296663661,
  height: 0.8026315789473684}
- {id: 3, label: HEAD, length: 0.09120642775298061, volume: 0.10150714929795183, height: 0.9078947368421051}
- {id: 4, label: ARM_A, length: 0.26603525946034867, volume: 0.08218472240113359,
  height: 0.8804824561403506}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
