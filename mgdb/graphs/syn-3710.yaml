id: syn-3710
topology: ARM*2+BODY+HEAD+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.01506766397365519, volume: 0.0004052802223251505,
  height: 0.9794520547945206}
- {id: 1, label: UNLABELED, length: 0.018882992418144694, volume: 0.000810560444650301,
  height: 0.9794520547945206}
- {id: 2, label: ARM_B, length: 0.18337649158950195, volume: 0.10641500694766096,
  height: 0.7645316549426138}
- {id: 3, label: LEG_B, length: 0.19366154116844922, volume: 0.26372163038443724,
  height: 0.21819960861056747}
- {id: 4, label: BODY, length: 0.05392325212406653, volume: 0.14248494673459935, height: 0.5146771037181997}
- {id: 5, label: HEAD, length: 0.07916964447301016, volume: 0.08122973598888374, height: 0.745814307458143}
- {id: 6, label: LEG_A, length: 0.19898213561006473, volume: 0.2508684576192682, height: 0.21819960861056747}
- {id: 7, label: LOWARM_A, length: 0.07816755700327879, volume: 0.020785085687818436,
  height: 0.822723609991942}
- {id: 8, label: ARM_A, length: 0.09546186505418364, volume: 0.09043538675312644,
  height: 0.7108066971080671}
- {id: 9, label: HEAD_UPARM, length: 0.08330685658564516, volume: 0.0428439092172302,
  height: 0.873668188736682}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 8]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 7]
- [5, 8]
- [5, 9]
- [7, 8]
- [7, 9]
- [8, 9]
