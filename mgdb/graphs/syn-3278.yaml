id: syn-3278
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16999400492981218, volume: 0.10759873854933175,
  height: 0.7430555555555556}
- {id: 1, label: LEG_B, length: 0.23615864578879514, volume: 0.24042649046403367,
  height: 0.2780349794238683}
- {id: 2, label: BODY, length: 0.07532569452033286, volume: 0.1777293887971167, height: 0.673525377229081}
- {id: 3, label: HEAD, length: 0.07503957223473538, volume: 0.1138309055413726, height: 0.9005083514887436}
- {id: 4, label: UNLABELED, length: 0.011971510075045873, volume: 0.005406217149722181,
  height: 0.5555555555555556}
- {id: 5, label: ARM_A, length: 0.20081358645618858, volume: 0.16203634179306203,
  height: 0.7254710851202081}
- {id: 6, label: LEG_A, length: 0.23069698599509011, volume: 0.19297191770536118,
  height: 0.2554012345679013}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
