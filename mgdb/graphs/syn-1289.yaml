id: syn-1289
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r+head_on_shoulder_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.09225418068351195, volume: 0.09210526315789473,
  height: 0.7474178403755868}
- {id: 1, label: LEG_B, length: 0.2546496827539676, volume: 0.2258483379501385, height: 0.42775169535732926}
- {id: 2, label: BODY, length: 0.0829014786357773, volume: 0.14811288088642657, height: 0.6894185626579993}
- {id: 3, label: HEAD_UPARM, length: 0.29136067597345733, volume: 0.2847126038781163,
  height: 0.948157027270003}
- {id: 4, label: LEG_A, length: 0.2788339819532858, volume: 0.24922091412742378, height: 0.2833594157537818}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
