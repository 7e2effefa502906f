id: syn-0396
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat+head_on_shoulder_l+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.30905360117755576, volume: 0.25388751634936785,
  height: 0.25342008675342}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.38393838716282475, volume: 0.5006539747129778,
  height: 0.8475308641975308}
- {id: 2, label: LEG_A, length: 0.3070080116596195, volume: 0.24545850893765442, height: 0.25747238466536704}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
