id: syn-1367
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 2
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.3052066605211822, volume: 0.25578611332801277, height: 0.2683982683982684}
- {id: 1, label: BODY_ARM, length: 0.09490251034080394, volume: 0.22705506783719073,
  height: 0.6693722943722943}
- {id: 2, label: ARM_A, length: 0.21609165093971403, volume: 0.09324288374567705,
  height: 0.6976256067165159}
- {id: 3, label: LEG_A, length: 0.26697586907644, volume: 0.2283852088321362, height: 0.3051948051948052}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.11682330912185981, volume: 0.19553072625698323,
  height: 0.8893698893698895}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
