id: syn-3266
topology: ARM+BODY_ARM+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+squat+hand_on_belly_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: squat
  left_arm_pose: hand_on_belly_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.13800934503516363, volume: 0.09257273572092359,
  height: 0.6315384615384615}
- {id: 1, label: LEG_B, length: 0.3161413955596507, volume: 0.28229323039531057, height: 0.2508050089445437}
- {id: 2, label: BODY_ARM, length: 0.06320267333664728, volume: 0.10393880906426478,
  height: 0.5769230769230769}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.15462091612359882, volume: 0.25455715204803775,
  height: 0.8307692307692308}
- {id: 4, label: LEG_A, length: 0.32802566994493954, volume: 0.2666380727714633, height: 0.245104895104895}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
