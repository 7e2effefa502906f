id: syn-0718
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+knee_raised_r+knee_raised_r+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: knee_raised_r
  left_arm_pose: knee_raised_r
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.17547197920061014, volume: 0.10502958579881658,
  height: 0.8446061643835617}
- {id: 1, label: LEG_B, length: 0.2299670639057741, volume: 0.24908966772872101, height: 0.4537671232876712}
- {id: 2, label: BODY, length: 0.07870390338311554, volume: 0.16431497496586256, height: 0.6858447488584474}
- {id: 3, label: LEG_A, length: 0.26595780764359184, volume: 0.26376877560309514,
  height: 0.26997716894977175}
- {id: 4, label: HEAD, length: 0.0800788789856885, volume: 0.1258534365043241, height: 0.9031963470319636}
- {id: 5, label: ARM_A, length: 0.16982036688121982, volume: 0.09194355939918071,
  height: 0.8267786124613347}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
