id: syn-3067
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.015187886840395305, volume: 0.000543056633048875,
  height: 0.8194444444444444}
- {id: 1, label: ARM_B, length: 0.16773628419387307, volume: 0.09875872769588828,
  height: 0.8306327160493827}
- {id: 2, label: UNLABELED, length: 0.014023639777740179, volume: 0.0006206361520558572,
  height: 0.8298611111111112}
- {id: 3, label: BODY, length: 0.07361094007666624, volume: 0.18083785880527536, height: 0.639814814814815}
- {id: 4, label: HEAD, length: 0.08045473358911948, volume: 0.12660977501939485, height: 0.8811728395061728}
- {id: 5, label: LEG_B, length: 0.23727498972943034, volume: 0.25190069821567107,
  height: 0.2723429951690821}
- {id: 6, label: ARM_A, length: 0.17309933094379928, volume: 0.09798293250581845,
  height: 0.8310185185185185}
- {id: 7, label: LEG_A, length: 0.20940066823084066, volume: 0.24204809930178428,
  height: 0.2777777777777779}
- {id: 8, label: UNLABELED, length: 0.014023639777740184, volume: 0.0003103180760279286,
  height: 0.8298611111111112}
- {id: 9, label: UNLABELED, length: 0.015187886840395305, volume: 0.0003878975950349108,
  height: 0.8194444444444444}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 6]
- [5, 7]
- [6, 8]
- [6, 9]
- [8, 9]
