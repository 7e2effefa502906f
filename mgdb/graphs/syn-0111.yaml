id: syn-0111
topology: BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 1
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.11914143330837763, volume: 0.10348635431456064,
  height: 0.580952380952381}
- {id: 1, label: BODY_LEGS, length: 0.13493594050387805, volume: 0.2765420413314402,
  height: 0.47797619047619044}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.2620647365963819, volume: 0.4265657043697743,
  height: 0.7928571428571427}
- {id: 3, label: LEG_A, length: 0.2638921150979803, volume: 0.10553715097018455, height: 0.16124794745484408}
- {id: 4, label: LEG_B, length: 0.21996577449338225, volume: 0.08786874901404006,
  height: 0.2002070393374741}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
