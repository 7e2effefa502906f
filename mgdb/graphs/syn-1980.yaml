id: syn-1980
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_r+squat+rest
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_r
  left_arm_pose: squat
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.1702468391812999, volume: 0.0874048376216633, height: 0.7222222222222221}
- {id: 1, label: BODY, length: 0.018511053709280308, volume: 0.027657319071022455,
  height: 0.7847222222222222}
- {id: 2, label: HEAD, length: 0.07734864713574173, volume: 0.11862773441264335, height: 0.9027777777777778}
- {id: 3, label: LOWBODY, length: 0.07756631355915147, volume: 0.18136262889081622,
  height: 0.6736111111111112}
- {id: 4, label: LEG_B, length: 0.2647526329593342, volume: 0.23099161607400984, height: 0.2680260047281323}
- {id: 5, label: LEG_A, length: 0.22899202326009843, volume: 0.2579743663872025, height: 0.31876693766937664}
- {id: 6, label: ARM_A, length: 0.16258249019509396, volume: 0.09598149754264239,
  height: 0.8499103942652325}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
