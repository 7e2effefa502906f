id: syn-3429
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17364303760702798, volume: 0.13171953255425708,
  height: 0.5742187500000001}
- {id: 1, label: LEG_B, length: 0.1424717501584518, volume: 0.0874234835837507, height: 0.1674107142857143}
- {id: 2, label: LEG_A, length: 0.0894886448799108, volume: 0.16182526432943795, height: 0.4077380952380952}
- {id: 3, label: BODY, length: 0.06604662704985614, volume: 0.12292710072342794, height: 0.594150641025641}
- {id: 4, label: HEAD, length: 0.09438008683219246, volume: 0.13361157484696717, height: 0.8585526315789472}
- {id: 5, label: LEG_A, length: 0.23845346812454177, volume: 0.2554813578185865, height: 0.24900793650793643}
- {id: 6, label: ARM_A, length: 0.19551638534801902, volume: 0.10701168614357262,
  height: 0.5868566176470589}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
