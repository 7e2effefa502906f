id: syn-0260
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r+arms_raised+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2567294228042768, volume: 0.22204724409448817,
  height: 0.7941798941798942}
- {id: 1, label: LEG_B, length: 0.2327300265160385, volume: 0.24456692913385827, height: 0.35012210012210027}
- {id: 2, label: BODY, length: 0.08042748061493307, volume: 0.19622047244094487, height: 0.5900297619047619}
- {id: 3, label: LEG_A, length: 0.24895674276202412, volume: 0.24204724409448816,
  height: 0.23369565217391297}
- {id: 4, label: ARM_A, length: 0.18115632730272738, volume: 0.09511811023622048,
  height: 0.8504464285714286}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
