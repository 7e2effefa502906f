id: syn-1320
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.188835426346832, volume: 0.08244170096021948, height: 0.9078525641025641}
- {id: 1, label: BODY, length: 0.08737707029338887, volume: 0.22194787379972566, height: 0.6737891737891738}
- {id: 2, label: LEG_B, length: 0.2358833804230365, volume: 0.24773662551440329, height: 0.3073941562313655}
- {id: 3, label: HEAD, length: 0.08053839582803721, volume: 0.11851851851851852, height: 0.9030448717948717}
- {id: 4, label: LEG_A, length: 0.24457908084910238, volume: 0.2353909465020576, height: 0.26043237807943687}
- {id: 5, label: ARM_A, length: 0.16278664625960299, volume: 0.09396433470507544,
  height: 0.7845326716294458}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
