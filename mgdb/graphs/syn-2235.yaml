id: syn-2235
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.13744127799889222, volume: 0.0976014481822296, height: 0.8439506172839506}
- {id: 1, label: LEG_B, length: 0.22240782497871384, volume: 0.2447578820334892, height: 0.2755555555555556}
- {id: 2, label: BODY, length: 0.0912528948782061, volume: 0.03884447126263388, height: 0.7466666666666667}
- {id: 3, label: LOWBODY, length: 0.06138613008006742, volume: 0.15024890632071203,
  height: 0.6808888888888888}
- {id: 4, label: HEAD, length: 0.12198823634107123, volume: 0.13901040880977522, height: 0.9288888888888888}
- {id: 5, label: LEG_A, length: 0.22240782497871384, volume: 0.23351938452255241,
  height: 0.2755555555555556}
- {id: 6, label: ARM_A, length: 0.1431158107443354, volume: 0.09601749886860764, height: 0.8439506172839506}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
