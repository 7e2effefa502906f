id: syn-2473
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.1920501311867495, volume: 0.1223613335274421, height: 0.6594634873323398}
- {id: 1, label: LEG_B, length: 0.29145451425129476, volume: 0.27696899111952245,
  height: 0.27825711820534943}
- {id: 2, label: LOWARM_A, length: 0.07207208546282502, volume: 0.08334546513320715,
  height: 0.5909090909090908}
- {id: 3, label: HEAD_UPARM, length: 0.15266932338936537, volume: 0.24108312709273547,
  height: 0.8364558938329429}
- {id: 4, label: LEG_A, length: 0.29175394570976526, volume: 0.2762410831270927, height: 0.27470093043863536}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
