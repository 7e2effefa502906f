id: syn-4330
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 660
nodes:
- {id: 0, label: LEG_B, length: 0.026364202754619395, volume: 0.01324753974261923,
  height: 0.006666666666666664}
- {id: 1, label: LEG_A, length: 0.192720992257936, volume: 0.14181175876860966, height: 0.24000000000000002}
- {id: 2, label: UNLABELED, length: 0.025588113086931992, volume: 0.004794347716376483,
  height: 0.016}
- {id: 3, label: ARM_B, length: 0.16645630708334652, volume: 0.11960635881907647,
  height: 0.7733333333333333}
- {id: 4, label: BODY_LEGS, length: 0.1518844398344434, volume: 0.37004794347716374,
  height: 0.6205128205128204}
- {id: 5, label: LEG_A, length: 0.19449883431671286, volume: 0.13638657582639416,
  height: 0.23333333333333336}
- {id: 6, label: UNLABELED, length: 0.020628784111417994, volume: 0.008957860206913956,
  height: 0.003333333333333336}
- {id: 7, label: HEAD_UPARM, length: 0.09133995130049698, volume: 0.15291445874337625,
  height: 0.9057777777777778}
- {id: 8, label: ARM_A, length: 0.13051837525409477, volume: 0.0522331566994701, height: 0.6733333333333333}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 6]
- [7, 8]
