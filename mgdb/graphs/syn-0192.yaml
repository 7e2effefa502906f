id: syn-0192
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.20209095282225345, volume: 0.093033381712627, height: 0.6491228070175438}
- {id: 1, label: LEG_B, length: 0.2572760191274252, volume: 0.25355587808417995, height: 0.2442289935364727}
- {id: 2, label: LOWBODY, length: 0.0761056377670025, volume: 0.16429608127721335,
  height: 0.587719298245614}
- {id: 3, label: BODY, length: 0.01588795561449946, volume: 0.012191582002902757,
  height: 0.7192982456140351}
- {id: 4, label: HEAD_UPARM, length: 0.09248027297023285, volume: 0.1467343976777939,
  height: 0.868421052631579}
- {id: 5, label: LEG_A, length: 0.2565374156458418, volume: 0.24658925979680696, height: 0.24921277552856494}
- {id: 6, label: ARM_A, length: 0.09962174605274482, volume: 0.08359941944847606,
  height: 0.6346749226006192}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
