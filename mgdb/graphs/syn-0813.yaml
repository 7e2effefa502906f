id: syn-0813
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r+hands_on_hips+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.16795974416424886, volume: 0.10222172351885099,
  height: 0.8453380468404774}
- {id: 1, label: LEG_B, length: 0.22248373957393305, volume: 0.25011220825852787,
  height: 0.45606414968259273}
- {id: 2, label: BODY, length: 0.06776499072989023, volume: 0.14833931777378814, height: 0.6790606653620351}
- {id: 3, label: HEAD, length: 0.08458253332028531, volume: 0.12197037701974864, height: 0.896404109589041}
- {id: 4, label: UNLABELED, length: 0.014152918794544575, volume: 0.004937163375224416,
  height: 0.5753424657534246}
- {id: 5, label: ARM_A, length: 0.19864338143465748, volume: 0.15798922800718132,
  height: 0.7293482772934828}
- {id: 6, label: LEG_A, length: 0.24441269198244067, volume: 0.21442998204667865,
  height: 0.2564026206075044}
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
