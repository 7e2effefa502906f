id: syn-0244
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat+a_pose+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
  left_arm_pose: a_pose
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10619914480603426, volume: 0.09526575660760964,
  height: 0.6346749226006192}
- {id: 1, label: LEG_B, length: 0.2705156588369599, volume: 0.25646238745280275, height: 0.24921277552856494}
- {id: 2, label: LOWBODY, length: 0.07786083503659368, volume: 0.1597444089456869,
  height: 0.587719298245614}
- {id: 3, label: BODY, length: 0.016254373886945065, volume: 0.013215219285506825,
  height: 0.7192982456140351}
- {id: 4, label: HEAD_UPARM, length: 0.09033325479274705, volume: 0.14086552425210572,
  height: 0.868421052631579}
- {id: 5, label: LEG_A, length: 0.2551476725307523, volume: 0.24368283473714783, height: 0.2442289935364727}
- {id: 6, label: ARM_A, length: 0.18368906010996783, volume: 0.09076386871914029,
  height: 0.6725146198830411}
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
