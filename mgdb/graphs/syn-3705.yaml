id: syn-3705
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+lunge_l+hand_on_belly_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: lunge_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_A, length: 0.23009539691901376, volume: 0.18648104048360506,
  height: 0.695925925925926}
- {id: 1, label: LEG_B, length: 0.28269110655626295, volume: 0.21139402821029493,
  height: 0.2506060606060606}
- {id: 2, label: UNLABELED, length: 0.014855752590150028, volume: 0.005251267020821885,
  height: 0.5125925925925925}
- {id: 3, label: LOWARM_A, length: 0.0849362183836844, volume: 0.16749099346644686,
  height: 0.6394771241830065}
- {id: 4, label: HEAD_UPARM, length: 0.11028111530492604, volume: 0.18904561274958784,
  height: 0.8733333333333332}
- {id: 5, label: LEG_A, length: 0.2771404102459628, volume: 0.24033705806924344, height: 0.2715839243498819}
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
