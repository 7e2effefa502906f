id: syn-0325
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: a_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1863246046157203, volume: 0.10065674842514408, height: 0.7357954545454546}
- {id: 1, label: LEG_B, length: 0.23882463644787486, volume: 0.24031631148639593,
  height: 0.2631857937980387}
- {id: 2, label: BODY, length: 0.08314320903102253, volume: 0.21954161640530762, height: 0.6825396825396826}
- {id: 3, label: HEAD, length: 0.0696179424451618, volume: 0.11218335343787696, height: 0.908225108225108}
- {id: 4, label: LEG_A, length: 0.2353621944389134, volume: 0.2298619488004289, height: 0.2631857937980387}
- {id: 5, label: ARM_A, length: 0.186727413021307, volume: 0.09744002144484654, height: 0.7357954545454546}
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
