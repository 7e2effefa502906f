id: syn-3697
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_r+hand_on_belly_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_A, length: 0.2551560320380897, volume: 0.1205513784461153, height: 0.8227598566308244}
- {id: 1, label: LEG_B, length: 0.24408828773545227, volume: 0.22807017543859648,
  height: 0.40834613415258575}
- {id: 2, label: LOWARM_A, length: 0.08935321706993955, volume: 0.16835839598997496,
  height: 0.5972222222222222}
- {id: 3, label: LEG_A, length: 0.2958188198629266, volume: 0.27612781954887217, height: 0.24317617866004956}
- {id: 4, label: HEAD_UPARM, length: 0.11558364329359185, volume: 0.20689223057644113,
  height: 0.7901433691756273}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
