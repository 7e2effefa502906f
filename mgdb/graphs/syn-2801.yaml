id: syn-2801
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose+walk_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
  left_arm_pose: walk_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19733252302917706, volume: 0.10426032969385571,
  height: 0.8907738095238097}
- {id: 1, label: LEG_B, length: 0.23085979661841027, volume: 0.25347891243845, height: 0.2700617283950617}
- {id: 2, label: BODY, length: 0.0767696906914796, volume: 0.20124170413187756, height: 0.6785714285714285}
- {id: 3, label: UNLABELED, length: 0.01184652838581035, volume: 0.007385998715478484,
  height: 0.7976190476190477}
- {id: 4, label: HEAD, length: 0.07116166250459688, volume: 0.10565189466923572, height: 0.9047619047619048}
- {id: 5, label: LEG_A, length: 0.23085979661841027, volume: 0.2449154356668808, height: 0.2700617283950617}
- {id: 6, label: ARM_A, length: 0.13792484032820773, volume: 0.08017555127381717,
  height: 0.7179802955665026}
- {id: 7, label: UNLABELED, length: 0.015974678991034517, volume: 0.0008563476771569257,
  height: 0.5416666666666666}
- {id: 8, label: UNLABELED, length: 0.02727048283287331, volume: 0.0020338257332476986,
  height: 0.5238095238095238}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
