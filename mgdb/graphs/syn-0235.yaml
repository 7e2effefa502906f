id: syn-0235
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10618299648893963, volume: 0.0890251021599533, height: 0.6346749226006192}
- {id: 1, label: LEG_B, length: 0.2704745250533881, volume: 0.2621132516053707, height: 0.24921277552856494}
- {id: 2, label: LOWBODY, length: 0.0735697887004147, volume: 0.14842381786339753,
  height: 0.587719298245614}
- {id: 3, label: BODY, length: 0.01625190229657416, volume: 0.012259194395796846,
  height: 0.7192982456140351}
- {id: 4, label: HEAD_UPARM, length: 0.09410089805276944, volume: 0.14871570344424984,
  height: 0.868421052631579}
- {id: 5, label: LEG_A, length: 0.25510887555616735, volume: 0.24387040280210157,
  height: 0.2442289935364727}
- {id: 6, label: ARM_A, length: 0.1843110138517466, volume: 0.09559252772913017, height: 0.7955043859649122}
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
