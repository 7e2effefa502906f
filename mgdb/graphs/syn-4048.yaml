id: syn-4048
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1890
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1890
nodes:
- {id: 0, label: ARM_B, length: 0.18853525742070396, volume: 0.10219269102990033,
  height: 0.8080014614541469}
- {id: 1, label: HEAD, length: 0.08860753255483024, volume: 0.12385382059800663, height: 0.7967132505175984}
- {id: 2, label: LOWBODY, length: 0.07268364001020645, volume: 0.1756810631229236,
  height: 0.5959547698678134}
- {id: 3, label: LEG_B, length: 0.22972917062374526, volume: 0.2605980066445183, height: 0.2702898550724638}
- {id: 4, label: LEG_A, length: 0.2301585218889724, volume: 0.24372093023255814, height: 0.28041793056959896}
- {id: 5, label: BODY, length: 0.05291943821236987, volume: 0.027375415282392027,
  height: 0.706234184495054}
- {id: 6, label: ARM_A, length: 0.13736643928917186, volume: 0.06657807308970098,
  height: 0.7962387853692201}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
