id: syn-2538
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat+head_on_shoulder_l+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.28456663384192465, volume: 0.26119402985074625,
  height: 0.28126431516262024}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.41396094083719814, volume: 0.4624670763827919,
  height: 0.8507869249394674}
- {id: 2, label: LEG_A, length: 0.30147242532087715, volume: 0.2763388937664618, height: 0.28768956289027653}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
