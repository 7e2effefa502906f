id: syn-0469
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17639066930558114, volume: 0.12115574039619129,
  height: 0.7230651340996169}
- {id: 1, label: LEG_B, length: 0.24061655514350755, volume: 0.23081974389843488,
  height: 0.28148148148148144}
- {id: 2, label: LOWBODY, length: 0.07660749798490137, volume: 0.17872386997920542,
  height: 0.6606349206349207}
- {id: 3, label: HEAD, length: 0.07907415703768211, volume: 0.11820072233774762, height: 0.8999999999999999}
- {id: 4, label: LEG_A, length: 0.23998167997943934, volume: 0.2404509138666958, height: 0.2869565217391304}
- {id: 5, label: BODY, length: 0.021123208084465342, volume: 0.03327131443581044,
  height: 0.7788888888888889}
- {id: 6, label: ARM_A, length: 0.16620623246442298, volume: 0.07737769508591441,
  height: 0.7338271604938272}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [5, 6]
