id: syn-2449
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat+lunge_l+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
  left_arm_pose: lunge_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.08637198546686341, volume: 0.06730076379881827,
  height: 0.6450189155107188}
- {id: 1, label: UNLABELED, length: 0.028581275617641073, volume: 0.006773310275255801,
  height: 0.6360655737704919}
- {id: 2, label: BODY, length: 0.06502969393120847, volume: 0.056708459432194845,
  height: 0.6459016393442624}
- {id: 3, label: LEG_B, length: 0.21413628175711308, volume: 0.2552240956910218, height: 0.27204253433761627}
- {id: 4, label: HEAD_UPARM, length: 0.09947000804812942, volume: 0.17012537829658453,
  height: 0.859289617486339}
- {id: 5, label: LOWBODY, length: 0.03810322010074967, volume: 0.03775760195993659,
  height: 0.540983606557377}
- {id: 6, label: LOWBODY, length: 0.03165462393907059, volume: 0.02853437094682231,
  height: 0.6352459016393442}
- {id: 7, label: LEG_A, length: 0.2267721177787513, volume: 0.27561608300907914, height: 0.27825711820534943}
- {id: 8, label: ARM_A, length: 0.20988079336047302, volume: 0.10195993659028679,
  height: 0.8405152224824354}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [0, 8]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 8]
