id: syn-3150
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r+arms_forward+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
  left_arm_pose: arms_forward
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.15817145654089187, volume: 0.10362851299144005,
  height: 0.7201710066070736}
- {id: 1, label: LEG_B, length: 0.222477801466663, volume: 0.24301189303840615, height: 0.4130808950086058}
- {id: 2, label: HEAD, length: 0.07823985222213443, volume: 0.11953639875766986, height: 0.9036144578313253}
- {id: 3, label: BODY, length: 0.07557893500810142, volume: 0.18794030755245816, height: 0.680722891566265}
- {id: 4, label: UNLABELED, length: 0.016796521061463364, volume: 0.007802439209150822,
  height: 0.7951807228915664}
- {id: 5, label: LEG_A, length: 0.2549025349301202, volume: 0.2486932808120597, height: 0.2677881336667424}
- {id: 6, label: ARM_A, length: 0.19383289877062576, volume: 0.08938716763881524,
  height: 0.8505372842722241}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
