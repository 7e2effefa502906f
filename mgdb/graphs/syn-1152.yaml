id: syn-1152
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+legs_together+walk_r+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: legs_together
  left_arm_pose: walk_r
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.2520098339600007, volume: 0.10702959830866808, height: 0.8099315068493151}
- {id: 1, label: BODY_LEGS, length: 0.3947700116208334, volume: 0.6352184637068359,
  height: 0.3703436673876472}
- {id: 2, label: HEAD, length: 0.130969771657341, volume: 0.14499647639182525, height: 0.8896051571313456}
- {id: 3, label: ARM_A, length: 0.22225038276182485, volume: 0.11275546159267091,
  height: 0.6652054794520549}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
