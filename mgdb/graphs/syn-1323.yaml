id: syn-1323
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17465908085614876, volume: 0.1072098633074243, height: 0.7465993004275163}
- {id: 1, label: LEG_B, length: 0.2598829794599798, volume: 0.2421602787456446, height: 0.2751840696117805}
- {id: 2, label: HEAD, length: 0.08646204393053246, volume: 0.10868399892790137, height: 0.8343373493975903}
- {id: 3, label: BODY, length: 0.08373865045879166, volume: 0.20195658000536051, height: 0.638821954484605}
- {id: 4, label: LEG_A, length: 0.23182124972187618, volume: 0.22594478692039668,
  height: 0.2711716430941156}
- {id: 5, label: ARM_A, length: 0.10600339793063339, volume: 0.09581881533101046,
  height: 0.820694542877392}
- {id: 6, label: LOWARM_A, length: 0.057432597642037835, volume: 0.018225676762262128,
  height: 0.9566265060240965}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [5, 6]
