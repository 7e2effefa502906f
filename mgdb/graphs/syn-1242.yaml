id: syn-1242
topology: ARM+BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+squat+hand_on_belly_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: squat
  left_arm_pose: hand_on_belly_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.2051664463014111, volume: 0.13296812749003986, height: 0.5694444444444443}
- {id: 1, label: LEG_B, length: 0.19392775742047316, volume: 0.08474435590969456,
  height: 0.1630409356725146}
- {id: 2, label: BODY_LEGS, length: 0.10178084483973959, volume: 0.18227091633466136,
  height: 0.42007797270955166}
- {id: 3, label: LOWARM_A, length: 0.06037834069270004, volume: 0.09487051792828685,
  height: 0.5713450292397662}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.14476406364107175, volume: 0.2453519256308101,
  height: 0.8330409356725145}
- {id: 5, label: LEG_A, length: 0.2939825471046044, volume: 0.2597941567065073, height: 0.24608819345661456}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
