id: syn-2353
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_l+arms_forward+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_l
  left_arm_pose: arms_forward
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.15825180056135285, volume: 0.08566460003024345,
  height: 0.7349624060150376}
- {id: 1, label: BODY, length: 0.018982354662723168, volume: 0.019809466202933616,
  height: 0.7828947368421052}
- {id: 2, label: HEAD, length: 0.077551216008461, volume: 0.13102978980795404, height: 0.9013157894736841}
- {id: 3, label: LOWBODY, length: 0.07237889709993509, volume: 0.17609254498714652,
  height: 0.6644736842105263}
- {id: 4, label: LEG_B, length: 0.2412883306854232, volume: 0.23975502797520037, height: 0.28289473684210525}
- {id: 5, label: ARM_A, length: 0.188517778662378, volume: 0.10804476032058068, height: 0.8382352941176471}
- {id: 6, label: LEG_A, length: 0.24302962231972675, volume: 0.23960381067594133,
  height: 0.2673572228443448}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
