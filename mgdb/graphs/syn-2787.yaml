id: syn-2787
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat+arms_forward+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
  left_arm_pose: arms_forward
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1526493803461119, volume: 0.09365341026169381, height: 0.6475694444444443}
- {id: 1, label: LEG_B, length: 0.24449453093090764, volume: 0.26426952400576964,
  height: 0.2452445652173912}
- {id: 2, label: BODY, length: 0.013760695578131548, volume: 0.016999793941891616,
  height: 0.7326388888888888}
- {id: 3, label: HEAD, length: 0.0784112703420689, volume: 0.11034411704100557, height: 0.8749999999999999}
- {id: 4, label: LOWBODY, length: 0.06475404930677588, volume: 0.16628889346795797,
  height: 0.5944444444444444}
- {id: 5, label: LEG_A, length: 0.2506000110842993, volume: 0.25231815371934885, height: 0.24592391304347822}
- {id: 6, label: ARM_A, length: 0.1953300624117048, volume: 0.09612610756233259, height: 0.8083600427350426}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
