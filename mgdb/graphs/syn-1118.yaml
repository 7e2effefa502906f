id: syn-1118
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+legs_together+arms_forward+head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: legs_together
  left_arm_pose: arms_forward
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.24943516753416894, volume: 0.10709516602866555,
  height: 0.7799086757990868}
- {id: 1, label: BODY_LEGS, length: 0.3997421580277638, volume: 0.6536989228167008,
  height: 0.3701033405431386}
- {id: 2, label: UNLABELED, length: 0.020627897337192933, volume: 0.006053592094720912,
  height: 0.7671232876712328}
- {id: 3, label: HEAD, length: 0.1259948652529696, volume: 0.13033027686281493, height: 0.8904109589041096}
- {id: 4, label: ARM_A, length: 0.20419991184790479, volume: 0.10282204219709784,
  height: 0.83245521601686}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
