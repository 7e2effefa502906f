id: syn-0359
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+squat+hand_on_belly_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: squat
  left_arm_pose: hand_on_belly_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.12151360437957011, volume: 0.10407896646828277,
  height: 0.6409356725146199}
- {id: 1, label: LEG_B, length: 0.33489243795586815, volume: 0.257802293511395, height: 0.24921277552856494}
- {id: 2, label: BODY_ARM, length: 0.0910916319861057, volume: 0.18594861373203658,
  height: 0.587719298245614}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.1366351168819103, volume: 0.2106256350704021,
  height: 0.8508771929824562}
- {id: 4, label: LEG_A, length: 0.31586720879654573, volume: 0.2415444912178836, height: 0.2442289935364727}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
