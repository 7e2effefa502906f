id: syn-1472
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
nodes:
- {id: 0, label: UNLABELED, length: 0.03898231435195761, volume: 0.0015120967741935486,
  height: 0.5815789473684209}
- {id: 1, label: ARM_B, length: 0.2397587828017673, volume: 0.08568548387096776, height: 0.7504537205081669}
- {id: 2, label: BODY_LEGS, length: 0.43738117074099514, volume: 0.6692288306451614,
  height: 0.3573517126148705}
- {id: 3, label: BODY, length: 0.03247824137922275, volume: 0.021925403225806453,
  height: 0.7894736842105263}
- {id: 4, label: HEAD_UPARM, length: 0.1040955836982165, volume: 0.13155241935483875,
  height: 0.9078947368421051}
- {id: 5, label: ARM_A, length: 0.14730390702784077, volume: 0.09009576612903228,
  height: 0.724342105263158}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
