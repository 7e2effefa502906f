id: syn-2358
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_l+arms_forward+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_l
  left_arm_pose: arms_forward
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17791673952876325, volume: 0.09729073385444335,
  height: 0.8018796992481202}
- {id: 1, label: BODY, length: 0.07413626495695848, volume: 0.18107308188510285, height: 0.6650219298245613}
- {id: 2, label: UNLABELED, length: 0.014527479194390899, volume: 0.007057752143887076,
  height: 0.7880116959064327}
- {id: 3, label: LEG_B, length: 0.23731830554509487, volume: 0.23950823404416788,
  height: 0.28289473684210525}
- {id: 4, label: HEAD, length: 0.07457949225559736, volume: 0.12719131820596494, height: 0.9013157894736841}
- {id: 5, label: LEG_A, length: 0.23903094692704177, volume: 0.2404948015481521, height: 0.2673572228443448}
- {id: 6, label: ARM_A, length: 0.1824907715921534, volume: 0.10738407831828187, height: 0.8403774587985113}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 6]
- [3, 5]
