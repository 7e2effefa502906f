id: syn-2811
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.17723361079903757, volume: 0.10354457572502684,
  height: 0.8523882113821136}
- {id: 1, label: LEG_B, length: 0.23321616264205208, volume: 0.24908700322234154,
  height: 0.4585711814564952}
- {id: 2, label: BODY, length: 0.08140174623694604, volume: 0.18324382384532759, height: 0.6894690040650407}
- {id: 3, label: HEAD, length: 0.08071446760751712, volume: 0.11428571428571428, height: 0.9019010043041609}
- {id: 4, label: LEG_A, length: 0.26159650163332077, volume: 0.25370569280343713,
  height: 0.2706703482129161}
- {id: 5, label: ARM_A, length: 0.1658375110811264, volume: 0.09613319011815252, height: 0.7116274179983179}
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
