id: syn-0838
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1700463200531279, volume: 0.10729166666666666, height: 0.8356997971602435}
- {id: 1, label: LEG_B, length: 0.2502341791326241, volume: 0.23993055555555554, height: 0.22046035805626593}
- {id: 2, label: BODY, length: 0.0804808047612253, volume: 0.2026909722222222, height: 0.5771626297577855}
- {id: 3, label: HEAD, length: 0.08218601027923297, volume: 0.1171875, height: 0.7808823529411765}
- {id: 4, label: LEG_A, length: 0.24700636572066187, volume: 0.22899305555555555,
  height: 0.22046035805626593}
- {id: 5, label: ARM_A, length: 0.1700463200531279, volume: 0.10390624999999999, height: 0.8356997971602435}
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
