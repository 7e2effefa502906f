id: syn-0074
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.13246572216284877, volume: 0.09836801916454559,
  height: 0.7030303030303031}
- {id: 1, label: HEAD, length: 0.09917101872173935, volume: 0.1434346459050756, height: 0.892549019607843}
- {id: 2, label: LEG_B, length: 0.2436753099176682, volume: 0.2224883964665369, height: 0.268148148148148}
- {id: 3, label: BODY, length: 0.0891849552319525, volume: 0.2043719119628687, height: 0.6608333333333333}
- {id: 4, label: LEG_A, length: 0.2535168189842081, volume: 0.23955681988321603, height: 0.27478260869565213}
- {id: 5, label: ARM_A, length: 0.18198617498158304, volume: 0.09178020661775715,
  height: 0.7888172043010752}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
