id: syn-3489
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: squat
nodes:
- {id: 0, label: ARM_C, length: 0.30017608736941587, volume: 0.19569385854380103,
  height: 0.7235331632653061}
- {id: 1, label: LEG_B, length: 0.23840773904003695, volume: 0.2506985153125514, height: 0.24888392857142852}
- {id: 2, label: LOWBODY, length: 0.05029609098866496, volume: 0.07713800471155427,
  height: 0.5539772727272726}
- {id: 3, label: UNLABELED, length: 0.012653506589784435, volume: 0.0038897715444036604,
  height: 0.5000000000000001}
- {id: 4, label: BODY, length: 0.06109653444126978, volume: 0.07801457294691283, height: 0.6028645833333334}
- {id: 5, label: HEAD, length: 0.0924123655452581, volume: 0.15537171971730676, height: 0.8585526315789472}
- {id: 6, label: LEG_A, length: 0.2449576760255699, volume: 0.23919355722347013, height: 0.24888392857142852}
edges:
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
