id: syn-0339
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.23585149130050728, volume: 0.09839181286549709,
  height: 0.5844054580896686}
- {id: 1, label: LEG_B, length: 0.1656802183432817, volume: 0.0682748538011696, height: 0.14518179506737858}
- {id: 2, label: LEG_A, length: 0.11675931558078029, volume: 0.17938596491228073,
  height: 0.39571150097465885}
- {id: 3, label: BODY_ARM, length: 0.0973687952013984, volume: 0.2456140350877193,
  height: 0.6052631578947368}
- {id: 4, label: HEAD_UPARM, length: 0.10552181300346922, volume: 0.15497076023391815,
  height: 0.868421052631579}
- {id: 5, label: LEG_A, length: 0.2788183665705632, volume: 0.25336257309941523, height: 0.24966261808367068}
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
