id: syn-0743
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_l+kick_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_l
  left_arm_pose: kick_r
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.16597822600778656, volume: 0.10183620592542526,
  height: 0.8852880658436214}
- {id: 1, label: LEG_B, length: 0.24559327293254274, volume: 0.22394953249971836,
  height: 0.2777777777777778}
- {id: 2, label: LOWBODY, length: 0.08455921151142556, volume: 0.2188802523375014,
  height: 0.6666666666666666}
- {id: 3, label: BODY, length: 0.013006188609050779, volume: 0.012278923059592205,
  height: 0.7916666666666666}
- {id: 4, label: HEAD, length: 0.07726715957167445, volume: 0.11546693702827532, height: 0.9027777777777778}
- {id: 5, label: LEG_A, length: 0.25300170304962755, volume: 0.2398332770079982, height: 0.26697530864197516}
- {id: 6, label: ARM_A, length: 0.16059423831789232, volume: 0.08775487214148925,
  height: 0.810648148148148}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
