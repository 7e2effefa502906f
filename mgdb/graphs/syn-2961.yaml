id: syn-2961
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.19910792879325592, volume: 0.09829658579750757,
  height: 0.8461799660441427}
- {id: 1, label: BODY_ARM, length: 0.11238410356821212, volume: 0.261411400339208,
  height: 0.6}
- {id: 2, label: HEAD_UPARM, length: 0.11317635583119906, volume: 0.16112381092839761,
  height: 0.7942105263157895}
- {id: 3, label: LEG_B, length: 0.2875995244166073, volume: 0.24017402846397756, height: 0.2572631578947368}
- {id: 4, label: LEG_A, length: 0.28773208739072564, volume: 0.23899417447090923,
  height: 0.24757894736842107}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
