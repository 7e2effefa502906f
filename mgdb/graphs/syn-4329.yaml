id: syn-4329
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 900
nodes:
- {id: 0, label: ARM_A, length: 0.12075285067706223, volume: 0.09115044247787608,
  height: 0.6715277777777777}
- {id: 1, label: LEG_A, length: 0.27136554144027064, volume: 0.22149178255372945,
  height: 0.2530864197530864}
- {id: 2, label: LOWBODY, length: 0.04378535920083, volume: 0.08242730720606826, height: 0.6041666666666666}
- {id: 3, label: BODY, length: 0.038240015651848966, volume: 0.03603034134007585,
  height: 0.6944444444444446}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.12396801811484495, volume: 0.25815423514538555,
  height: 0.8680555555555557}
- {id: 5, label: LEG_B, length: 0.27100240175219853, volume: 0.22604298356510744,
  height: 0.2718253968253968}
- {id: 6, label: ARM_B, length: 0.13088581316294481, volume: 0.08470290771175726,
  height: 0.592361111111111}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
