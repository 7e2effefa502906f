id: syn-1277
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.09828265064612755, volume: 0.10981450840372725,
  height: 0.7221283783783784}
- {id: 1, label: LEG_B, length: 0.24361591914178973, volume: 0.2341722546372899, height: 0.41490138787436087}
- {id: 2, label: LOWBODY, length: 0.08759339577607232, volume: 0.12470608725942699,
  height: 0.6679536679536681}
- {id: 3, label: BODY, length: 0.0207496660850709, volume: 0.013062788469912042, height: 0.777027027027027}
- {id: 4, label: HEAD_UPARM, length: 0.09065075381193094, volume: 0.14508403727248978,
  height: 0.8986486486486487}
- {id: 5, label: LEG_A, length: 0.258479177358698, volume: 0.2117913437255073, height: 0.26535626535626533}
- {id: 6, label: ARM_A, length: 0.20062843718031056, volume: 0.16136898023164678,
  height: 0.7253705318221448}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 6]
