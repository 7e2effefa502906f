id: syn-0356
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.28419522341884873, volume: 0.2637430512662137,
  height: 0.8992361927144537}
- {id: 1, label: LEG_B, length: 0.2566406734324921, volume: 0.24135268684373068, height: 0.3974358974358976}
- {id: 2, label: BODY, length: 0.022590834964791532, volume: 0.024243360098826435,
  height: 0.7623873873873874}
- {id: 3, label: LEG_A, length: 0.27500601795802243, volume: 0.24135268684373068,
  height: 0.2652761457109282}
- {id: 4, label: LOWBODY, length: 0.07391747437678171, volume: 0.14746757257566398,
  height: 0.6493416493416494}
- {id: 5, label: ARM_A, length: 0.08764977584906332, volume: 0.08184064237183447,
  height: 0.7015015015015018}
edges:
- [0, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
