id: syn-1685
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat+head_on_shoulder_l+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.28699003408636153, volume: 0.26013639181649106,
  height: 0.247702589807853}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.4180765744217143, volume: 0.5010539367637942,
  height: 0.8593517692536423}
- {id: 2, label: LEG_A, length: 0.2949333914919242, volume: 0.23880967141971485, height: 0.25132598939208484}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
