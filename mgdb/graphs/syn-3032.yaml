id: syn-3032
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.24629175505092912, volume: 0.26326255237554147,
  height: 0.2451770451770452}
- {id: 1, label: ARM_B, length: 0.16596283627940914, volume: 0.10141325189972303,
  height: 0.6860398860398861}
- {id: 2, label: BODY, length: 0.0718665018221779, volume: 0.16227540657623749, height: 0.6003418803418802}
- {id: 3, label: HEAD, length: 0.09038412091022296, volume: 0.1090831617072651, height: 0.8683760683760683}
- {id: 4, label: LEG_A, length: 0.2591115673479562, volume: 0.26361764079255734, height: 0.2441724941724941}
- {id: 5, label: ARM_A, length: 0.1663832185893047, volume: 0.10034798664867552, height: 0.6860398860398861}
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
