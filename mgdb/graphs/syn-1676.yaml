id: syn-1676
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+t_pose+head_on_shoulder_l+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: t_pose
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_A, length: 0.16515449339572494, volume: 0.10678473759604114,
  height: 0.8837018837018837}
- {id: 1, label: LEG_B, length: 0.25659929290344974, volume: 0.23349394452402655,
  height: 0.2738554881412024}
- {id: 2, label: BODY, length: 0.09199123756778829, volume: 0.2341450709727829, height: 0.7162162162162162}
- {id: 3, label: HEAD_UPARM, length: 0.2333758194116542, volume: 0.20223987498372184,
  height: 0.9663733500942803}
- {id: 4, label: LEG_A, length: 0.25287915672138284, volume: 0.22333637192342753,
  height: 0.2738554881412024}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
