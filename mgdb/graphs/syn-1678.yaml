id: syn-1678
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_r+head_on_shoulder_l+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.19742454074994745, volume: 0.1041914584159725, height: 0.8756256256256257}
- {id: 1, label: LEG_B, length: 0.2143201644183145, volume: 0.24157080523601743, height: 0.49406723796967705}
- {id: 2, label: BODY, length: 0.07702010885475517, volume: 0.19621843183921722, height: 0.7100225225225225}
- {id: 3, label: LEG_A, length: 0.26362895118710705, volume: 0.25228084093613645,
  height: 0.2742448330683625}
- {id: 4, label: HEAD_UPARM, length: 0.2476062347898758, volume: 0.20573846357265635,
  height: 0.9568405614917243}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
