id: syn-3553
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_l+arms_forward+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_l
  left_arm_pose: arms_forward
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.20154012454914907, volume: 0.10953321807853793,
  height: 0.827190827190827}
- {id: 1, label: LEG_B, length: 0.24564494479675228, volume: 0.2748209434428254, height: 0.22850297850297846}
- {id: 2, label: BODY, length: 0.06819507914800889, volume: 0.14948135342059768, height: 0.5658810325476992}
- {id: 3, label: HEAD, length: 0.08540824484781612, volume: 0.13441590516176835, height: 0.746943115364168}
- {id: 4, label: ARM_A, length: 0.15511453792655086, volume: 0.09928377377130156,
  height: 0.7044402356902358}
- {id: 5, label: LEG_A, length: 0.20107151091477948, volume: 0.23073598419362806,
  height: 0.3836780503447169}
- {id: 6, label: UNLABELED, length: 0.043025557816943255, volume: 0.001728821931341072,
  height: 0.6945646945646945}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
