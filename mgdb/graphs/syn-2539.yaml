id: syn-2539
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r+head_on_shoulder_l+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.10791391394481371, volume: 0.08601028545874638,
  height: 0.7411764705882352}
- {id: 1, label: BODY, length: 0.08388882398030119, volume: 0.13624506223447863, height: 0.686031746031746}
- {id: 2, label: HEAD_UPARM, length: 0.25773867861733274, volume: 0.30237758068122533,
  height: 0.9424242424242423}
- {id: 3, label: LEG_B, length: 0.2811312761022828, volume: 0.23917418200790042, height: 0.4204232804232804}
- {id: 4, label: LEG_A, length: 0.26932730735526955, volume: 0.23619288961764925,
  height: 0.2809456264775413}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
