id: syn-2436
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together+squat+head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
  left_arm_pose: squat
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.2231923315822096, volume: 0.09966751720405165, height: 0.7998232434821032}
- {id: 1, label: BODY, length: 0.02752586187193846, volume: 0.022113972009587878,
  height: 0.7876712328767123}
- {id: 2, label: HEAD, length: 0.10002968569702289, volume: 0.12410113662723267, height: 0.9041095890410958}
- {id: 3, label: BODY_LEGS, length: 0.381868756508283, volume: 0.6492693110647182,
  height: 0.35841006063328107}
- {id: 4, label: ARM_A, length: 0.267383364340546, volume: 0.10484806309440965, height: 0.8535007610350075}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
