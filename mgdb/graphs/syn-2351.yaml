id: syn-2351
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together+arms_raised+head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
  left_arm_pose: arms_raised
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.24861996215146187, volume: 0.09883191747572816,
  height: 0.6666666666666666}
- {id: 1, label: BODY_LEGS, length: 0.39766109660516896, volume: 0.6701304611650486,
  height: 0.3109199438202246}
- {id: 2, label: HEAD, length: 0.11918563365591295, volume: 0.12173847087378642, height: 0.7746199603436881}
- {id: 3, label: ARM_A, length: 0.2345333075874563, volume: 0.1092991504854369, height: 0.8318231243204058}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
