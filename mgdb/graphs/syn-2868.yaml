id: syn-2868
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.07928642913777298, volume: 0.07859078590785908,
  height: 0.47681755829903977}
- {id: 1, label: LOWBODY, length: 0.032473543064665635, volume: 0.016561276723878346,
  height: 0.5061728395061729}
- {id: 2, label: UNLABELED, length: 0.014720100654742923, volume: 0.007025996185887783,
  height: 0.5198902606310013}
- {id: 3, label: BODY, length: 0.01472010065474289, volume: 0.013249021379102676,
  height: 0.5528120713305898}
- {id: 4, label: HEAD_UPARM, length: 0.08913841848644385, volume: 0.14975409013349392,
  height: 0.6728395061728396}
- {id: 5, label: LOWBODY, length: 0.05857593882873071, volume: 0.11974304928234467,
  height: 0.44855967078189296}
- {id: 6, label: LEG_B, length: 0.23055538260725145, volume: 0.24982435009535275,
  height: 0.1885521885521885}
- {id: 7, label: ARM_A, length: 0.1892666554032245, volume: 0.09705911873933554, height: 0.7770723104056438}
- {id: 8, label: LEG_A, length: 0.25382806031400457, volume: 0.26708822643781993,
  height: 0.19700551615445228}
- {id: 9, label: UNLABELED, length: 0.037435370848420725, volume: 0.001104085114925223,
  height: 0.9894179894179894}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
- [7, 9]
