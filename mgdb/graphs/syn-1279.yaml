id: syn-1279
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+t_pose+head_on_shoulder_l+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: t_pose
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_A, length: 0.18313002281477184, volume: 0.11813328741174443,
  height: 0.8703396851698426}
- {id: 1, label: LEG_B, length: 0.257326634280789, volume: 0.23816084036507662, height: 0.2639314145744029}
- {id: 2, label: BODY, length: 0.07818241592943427, volume: 0.20216979507490956, height: 0.6901408450704225}
- {id: 3, label: HEAD_UPARM, length: 0.2273535928963934, volume: 0.2143964181160668,
  height: 0.9480214621059692}
- {id: 4, label: LEG_A, length: 0.25400733407861154, volume: 0.2271396590322025, height: 0.2639314145744029}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
