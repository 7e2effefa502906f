id: syn-0675
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+legs_together+arms_forward+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: legs_together
  left_arm_pose: arms_forward
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.23021705490494626, volume: 0.10215651400622497,
  height: 0.8244863013698629}
- {id: 1, label: BODY_LEGS, length: 0.3867806971948356, volume: 0.6724099599822143,
  height: 0.37079173438588336}
- {id: 2, label: HEAD, length: 0.11141022454906173, volume: 0.12572254335260116, height: 0.896404109589041}
- {id: 3, label: ARM_A, length: 0.21412519984187772, volume: 0.09793241440640284,
  height: 0.8447488584474886}
- {id: 4, label: UNLABELED, length: 0.05746682350927876, volume: 0.0017785682525566916,
  height: 0.8297455968688845}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
