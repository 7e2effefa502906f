id: syn-2560
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24554168773966478, volume: 0.25152782245094885,
  height: 0.27938167765401223}
- {id: 1, label: ARM_B, length: 0.14701495020570932, volume: 0.08480754797898574,
  height: 0.9132530120481929}
- {id: 2, label: LOWBODY, length: 0.06670880499256099, volume: 0.17733461992066044,
  height: 0.680722891566265}
- {id: 3, label: BODY, length: 0.013417510816415994, volume: 0.02594617776348236,
  height: 0.7891566265060241}
- {id: 4, label: LEG_A, length: 0.2492726659858012, volume: 0.24380829848825988, height: 0.2951807228915662}
- {id: 5, label: HEAD, length: 0.08290374092070951, volume: 0.119652621421679, height: 0.9036144578313253}
- {id: 6, label: ARM_A, length: 0.19514063933913828, volume: 0.0969229119759837, height: 0.7933271547729379}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
