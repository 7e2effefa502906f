id: syn-1690
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16965136271615755, volume: 0.09938603223330776,
  height: 0.8628571428571427}
- {id: 1, label: LEG_B, length: 0.22644688770017457, volume: 0.25230237912509595,
  height: 0.27499999999999997}
- {id: 2, label: BODY, length: 0.06566394820967521, volume: 0.1908096699923254, height: 0.6875}
- {id: 3, label: HEAD, length: 0.14213955095766043, volume: 0.11981964696853416, height: 0.9372043010752682}
- {id: 4, label: LEG_A, length: 0.22607603292469772, volume: 0.24270913277052958,
  height: 0.27499999999999997}
- {id: 5, label: ARM_A, length: 0.17002221749163446, volume: 0.09497313891020723,
  height: 0.8628571428571427}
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
