id: syn-0309
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.13705766609502779, volume: 0.09542989930286601,
  height: 0.6813913785744772}
- {id: 1, label: HEAD, length: 0.07912609857002088, volume: 0.11417505809450039, height: 0.9077800134138164}
- {id: 2, label: LEG_B, length: 0.23880839004510743, volume: 0.24430673896204494,
  height: 0.40819692932368995}
- {id: 3, label: BODY, length: 0.01850484087150221, volume: 0.014562354763749034,
  height: 0.7887323943661971}
- {id: 4, label: LOWBODY, length: 0.0667469259937048, volume: 0.16994577846630518,
  height: 0.6830985915492958}
- {id: 5, label: LEG_A, length: 0.26243449035295763, volume: 0.2635166537567777, height: 0.2765870585833842}
- {id: 6, label: ARM_A, length: 0.19732158807167932, volume: 0.09806351665375679,
  height: 0.8396420187793429}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
