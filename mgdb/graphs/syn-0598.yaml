id: syn-0598
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.12583117195303722, volume: 0.10300820419325432,
  height: 0.6470588235294118}
- {id: 1, label: LEG_B, length: 0.28303759187093896, volume: 0.2684087916540059, height: 0.2598387861545757}
- {id: 2, label: BODY, length: 0.07707636809469717, volume: 0.09541172895776359, height: 0.5891812865497075}
- {id: 3, label: HEAD_UPARM, length: 0.10958102945240143, volume: 0.17978324723994735,
  height: 0.8586171310629516}
- {id: 4, label: LEG_A, length: 0.27864266667588794, volume: 0.25554542692190824,
  height: 0.2598387861545757}
- {id: 5, label: ARM_A, length: 0.12583117195303722, volume: 0.09784260103312063,
  height: 0.6480908152734778}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
