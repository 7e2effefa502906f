id: syn-0080
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: rest
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1604311609205016, volume: 0.1002792924591036, height: 0.7657142857142856}
- {id: 1, label: LEG_B, length: 0.2598854663562736, volume: 0.24032451123819656, height: 0.2631857937980387}
- {id: 2, label: BODY, length: 0.08707867869708256, volume: 0.22077403910094426, height: 0.6825396825396826}
- {id: 3, label: HEAD, length: 0.07603500379556406, volume: 0.11158398723234472, height: 0.908225108225108}
- {id: 4, label: LEG_A, length: 0.2561385293100766, volume: 0.22995079132863414, height: 0.2631857937980387}
- {id: 5, label: ARM_A, length: 0.16043116092050164, volume: 0.0970873786407767, height: 0.7657142857142856}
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
