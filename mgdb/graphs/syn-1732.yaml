id: syn-1732
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.18631923990995283, volume: 0.21772300469483566,
  height: 0.49509803921568624}
- {id: 1, label: BODY, length: 0.08309905945305165, volume: 0.1817292644757433, height: 0.7026909722222221}
- {id: 2, label: LEG_A, length: 0.2660503993061578, volume: 0.2788536776212832, height: 0.28674768518518523}
- {id: 3, label: ARM_B, length: 0.19506441272301317, volume: 0.10172143974960873,
  height: 0.9155815972222222}
- {id: 4, label: ARM_A, length: 0.19567355394276173, volume: 0.10798122065727697,
  height: 0.8081349206349207}
- {id: 5, label: HEAD, length: 0.0737933346650627, volume: 0.11199139280125193, height: 0.921875}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
