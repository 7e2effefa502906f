id: syn-0866
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.25414560336866876, volume: 0.2127461753021723, height: 0.21283950617283945}
- {id: 1, label: BODY, length: 0.09384993267848774, volume: 0.20615332600794523, height: 0.5393518518518517}
- {id: 2, label: ARM_A, length: 0.2072546726931185, volume: 0.11926295325838898, height: 0.8165577342047929}
- {id: 3, label: LEG_A, length: 0.2507300299934231, volume: 0.2411461414926887, height: 0.25498575498575493}
- {id: 4, label: HEAD_UPARM, length: 0.1940197612663019, volume: 0.22069140393880485,
  height: 0.7446913580246916}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
