id: syn-2349
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r+arms_raised+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.27542980658231636, volume: 0.24662798583377288,
  height: 0.790222222222222}
- {id: 1, label: LEG_B, length: 0.24206841483175134, volume: 0.24188079270590007,
  height: 0.3498236331569665}
- {id: 2, label: BODY, length: 0.07401831536197777, volume: 0.17270740712832489, height: 0.5780246913580247}
- {id: 3, label: ARM_A, length: 0.17702609359724186, volume: 0.10255444201642679,
  height: 0.8385185185185186}
- {id: 4, label: LEG_A, length: 0.23145736962671276, volume: 0.2362293723155753, height: 0.23412135539795106}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
