id: syn-3029
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.22861835377520845, volume: 0.263228826783941, height: 0.2451770451770452}
- {id: 1, label: ARM_B, length: 0.18755904322731895, volume: 0.10143282735139736,
  height: 0.6515837104072398}
- {id: 2, label: BODY, length: 0.06758574098652148, volume: 0.16257625195063127, height: 0.6003418803418802}
- {id: 3, label: HEAD, length: 0.08500034967957272, volume: 0.10873882820258192, height: 0.8683760683760683}
- {id: 4, label: LEG_A, length: 0.24367746910405946, volume: 0.26358348701943535,
  height: 0.2441724941724941}
- {id: 5, label: ARM_A, length: 0.18755904322731895, volume: 0.10043977869201304,
  height: 0.6515837104072398}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
