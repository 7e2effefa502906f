id: syn-0030
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: rest
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.15270925585674153, volume: 0.10209913177272228,
  height: 0.7595720720720721}
- {id: 1, label: LEG_B, length: 0.26816276133796585, volume: 0.2545334652159578, height: 0.2728579643473259}
- {id: 2, label: BODY, length: 0.07186069177249041, volume: 0.1797999780195626, height: 0.6765765765765767}
- {id: 3, label: HEAD, length: 0.0826895024529092, volume: 0.11902406857896473, height: 0.897804054054054}
- {id: 4, label: LEG_A, length: 0.27186853272315137, volume: 0.24321353994944503,
  height: 0.27257044278320863}
- {id: 5, label: ARM_A, length: 0.15270925585674155, volume: 0.10132981646334763,
  height: 0.7595720720720721}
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
