id: syn-2794
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+kick_r+arm_raised_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: kick_r
  left_arm_pose: arm_raised_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.25789137117502003, volume: 0.2140268599445747,
  height: 0.7668997668997669}
- {id: 1, label: BODY, length: 0.07833061375923975, volume: 0.18865913451289704, height: 0.566250742721331}
- {id: 2, label: LEG_B, length: 0.2315030550370075, volume: 0.25143892560221703, height: 0.3416386083052749}
- {id: 3, label: ARM_A, length: 0.1826291696017436, volume: 0.09987209550202515, height: 0.8240740740740741}
- {id: 4, label: LEG_A, length: 0.24964579042698917, volume: 0.2460029844382861, height: 0.22412807318467692}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
