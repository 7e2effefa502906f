id: syn-1048
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c4
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.07923167283523071, volume: 0.08553615960099752,
  height: 0.7819209039548025}
- {id: 1, label: LOWARM_B, length: 0.07986459541982353, volume: 0.03266832917705736,
  height: 0.9581256231306082}
- {id: 2, label: HEAD, length: 0.07135446483386909, volume: 0.029010806317539488,
  height: 0.9055690072639225}
- {id: 3, label: LEG_B, length: 0.19205144599352084, volume: 0.2551122194513716, height: 0.23751717819514434}
- {id: 4, label: LOWBODY, length: 0.03973852431308939, volume: 0.047132169576059854,
  height: 0.5059322033898305}
- {id: 5, label: BODY, length: 0.04964784564158689, volume: 0.11288445552784707, height: 0.58545197740113}
- {id: 6, label: HEAD, length: 0.06634510517837974, volume: 0.057356608478802994,
  height: 0.8220338983050848}
- {id: 7, label: LEG_A, length: 0.19131561269557634, volume: 0.24364089775561099,
  height: 0.23751717819514434}
- {id: 8, label: LOWARM_A, length: 0.07986459541982353, volume: 0.030839567747298426,
  height: 0.9581256231306082}
- {id: 9, label: HEAD, length: 0.07135446483386906, volume: 0.025685785536159602,
  height: 0.9055690072639226}
- {id: 10, label: ARM_A, length: 0.07923167283523071, volume: 0.0801330008312552,
  height: 0.7819209039548023}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [0, 10]
- [1, 2]
- [1, 6]
- [1, 8]
- [1, 9]
- [2, 6]
- [2, 8]
- [2, 9]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 10]
- [6, 8]
- [6, 9]
- [6, 10]
- [8, 9]
- [8, 10]
- [9, 10]
