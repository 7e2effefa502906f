id: syn-1377
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_crossed~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
  seed: 1
  index: 2
  pose: arms_crossed
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.06768756447459062, volume: 0.08467366741991227,
  height: 0.8035714285714286}
- {id: 1, label: LEG_B, length: 0.3599253944206393, volume: 0.23102485710487836, height: 0.28062770562770567}
- {id: 2, label: BODY_ARM, length: 0.12787911505963875, volume: 0.24312109530772297,
  height: 0.7065476190476192}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.12537495774474258, volume: 0.20736408347733615,
  height: 0.9133333333333333}
- {id: 4, label: LEG_A, length: 0.3191329683003888, volume: 0.2338162966901502, height: 0.2994462901439647}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
