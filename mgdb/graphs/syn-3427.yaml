id: syn-3427
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.16248900502600067, volume: 0.10139318885448916,
  height: 0.6785714285714285}
- {id: 1, label: HEAD_UPARM, length: 0.09718132658162144, volume: 0.15956180042867346,
  height: 0.8909321496512366}
- {id: 2, label: LEG_B, length: 0.26469444818172233, volume: 0.25410812098118596,
  height: 0.27247451343836876}
- {id: 3, label: BODY, length: 0.07777368128642137, volume: 0.14116456299118835, height: 0.6694277108433736}
- {id: 4, label: LEG_A, length: 0.21679025886657205, volume: 0.22880447725648959,
  height: 0.4603530400672457}
- {id: 5, label: ARM_A, length: 0.18107128005766215, volume: 0.11496784948797331,
  height: 0.6796598157335224}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
