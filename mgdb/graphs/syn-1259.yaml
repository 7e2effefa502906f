id: syn-1259
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l+hands_on_head+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
  left_arm_pose: hands_on_head
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.16793654440975453, volume: 0.10868421052631581,
  height: 0.864481409001957}
- {id: 1, label: LEG_B, length: 0.23656577049048605, volume: 0.22350877192982457,
  height: 0.2671232876712329}
- {id: 2, label: BODY, length: 0.07818788121314335, volume: 0.19552631578947371, height: 0.636986301369863}
- {id: 3, label: UNLABELED, length: 0.01679817137351485, volume: 0.008947368421052633,
  height: 0.7549467275494671}
- {id: 4, label: HEAD_UPARM, length: 0.25943727459123844, volume: 0.23070175438596494,
  height: 0.8973133694382499}
- {id: 5, label: LEG_A, length: 0.24107435792186263, volume: 0.23263157894736844,
  height: 0.2547292889758643}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
