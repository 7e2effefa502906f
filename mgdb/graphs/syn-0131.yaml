id: syn-0131
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1822111059963913, volume: 0.09205891770733267, height: 0.8124999999999999}
- {id: 1, label: LEG_B, length: 0.24159161746693308, volume: 0.23919308357348698,
  height: 0.24858299595141695}
- {id: 2, label: BODY, length: 0.0802335288650145, volume: 0.21837976304835088, height: 0.6240384615384615}
- {id: 3, label: HEAD, length: 0.07956898278107898, volume: 0.1131924431636247, height: 0.8836538461538461}
- {id: 4, label: LEG_A, length: 0.23800436088773821, volume: 0.24671789945565156,
  height: 0.2575091575091575}
- {id: 5, label: ARM_A, length: 0.1783904040028439, volume: 0.09045789305155297, height: 0.8124999999999999}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
