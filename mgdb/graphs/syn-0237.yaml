id: syn-0237
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l+t_pose+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
  left_arm_pose: t_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19307153518747297, volume: 0.14337254901960786,
  height: 0.6833746898263029}
- {id: 1, label: LEG_B, length: 0.2230300257769671, volume: 0.19733333333333336, height: 0.23461538461538461}
- {id: 2, label: UNLABELED, length: 0.016210481289979106, volume: 0.009725490196078433,
  height: 0.49401709401709404}
- {id: 3, label: BODY, length: 0.07620662637659632, volume: 0.18525490196078434, height: 0.631111111111111}
- {id: 4, label: HEAD, length: 0.07881252529857452, volume: 0.11262745098039216, height: 0.8836538461538461}
- {id: 5, label: LEG_A, length: 0.23815637097878362, volume: 0.2454901960784314, height: 0.2576312576312575}
- {id: 6, label: ARM_A, length: 0.17451243509162626, volume: 0.10619607843137255,
  height: 0.8097902097902095}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
