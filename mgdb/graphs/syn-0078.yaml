id: syn-0078
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: t_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1672002943401633, volume: 0.10281370849446592, height: 0.8480913026367572}
- {id: 1, label: LEG_B, length: 0.25354820798563393, volume: 0.23909854647286305,
  height: 0.2631857937980387}
- {id: 2, label: BODY, length: 0.08826899925205903, volume: 0.21602880384051207, height: 0.6825396825396826}
- {id: 3, label: HEAD, length: 0.07390989812925074, volume: 0.11268169089211895, height: 0.908225108225108}
- {id: 4, label: LEG_A, length: 0.24987230595272966, volume: 0.22869715962128284,
  height: 0.2631857937980387}
- {id: 5, label: ARM_A, length: 0.16720029434016329, volume: 0.10068009067875716,
  height: 0.8480913026367572}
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
