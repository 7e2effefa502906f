id: syn-0771
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+t_pose+arm_on_body_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.21341600969100222, volume: 0.10270637526893896,
  height: 0.8966693966693965}
- {id: 1, label: LEG_B, length: 0.2959918456978035, volume: 0.2589740686219001, height: 0.2723787617404637}
- {id: 2, label: BODY_ARM, length: 0.0901735229346042, volume: 0.2149246970897973,
  height: 0.6756756756756759}
- {id: 3, label: HEAD_UPARM, length: 0.10409954212377948, volume: 0.19182425546370738,
  height: 0.8916269210386858}
- {id: 4, label: LEG_A, length: 0.29631907955281056, volume: 0.2315706035556562, height: 0.26596161378770067}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
