id: syn-2537
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_r+head_on_shoulder_l+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_A, length: 0.1847093957713501, volume: 0.11930437424058324, height: 0.8137634408602149}
- {id: 1, label: LEG_B, length: 0.22913533359244917, volume: 0.23397630619684082,
  height: 0.4866666666666666}
- {id: 2, label: BODY, length: 0.08446821859462234, volume: 0.16547691373025517, height: 0.7000000000000001}
- {id: 3, label: HEAD_UPARM, length: 0.2357090991775231, volume: 0.23025516403402185,
  height: 0.95015873015873}
- {id: 4, label: LEG_A, length: 0.2659779528640552, volume: 0.2509872417982989, height: 0.28750000000000003}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
