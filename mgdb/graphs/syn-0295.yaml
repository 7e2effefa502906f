id: syn-0295
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+squat+knee_raised_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: squat
  left_arm_pose: knee_raised_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.19206771338091533, volume: 0.09826415094339623,
  height: 0.796055796055796}
- {id: 1, label: LEG_B, length: 0.24161538856313605, volume: 0.2599245283018868, height: 0.22096908939014195}
- {id: 2, label: BODY, length: 0.0717809555980141, volume: 0.18822641509433966, height: 0.5407407407407406}
- {id: 3, label: LEG_A, length: 0.23421497958837595, volume: 0.2510188679245283, height: 0.22096908939014195}
- {id: 4, label: HEAD, length: 0.08410778052919653, volume: 0.10973584905660377, height: 0.7925925925925927}
- {id: 5, label: ARM_A, length: 0.17621318234036204, volume: 0.09283018867924529,
  height: 0.6247165532879819}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
