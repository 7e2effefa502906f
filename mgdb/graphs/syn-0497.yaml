id: syn-0497
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.21921874230147237, volume: 0.10159539109239972,
  height: 0.8409207818930041}
- {id: 1, label: LEG_B, length: 0.14321033943934885, volume: 0.07278971859073786,
  height: 0.14641203703703703}
- {id: 2, label: BODY_LEGS, length: 0.20554381214715395, volume: 0.5258143142034123,
  height: 0.5349945533769064}
- {id: 3, label: BODY, length: 0.025583509551355885, volume: 0.03201861289607799,
  height: 0.7974537037037036}
- {id: 4, label: LEG_A, length: 0.14722388264765507, volume: 0.07511633060048747,
  height: 0.14988425925925924}
- {id: 5, label: HEAD, length: 0.0812847187426645, volume: 0.11145579437181474, height: 0.9027777777777777}
- {id: 6, label: ARM_A, length: 0.17793499517034947, volume: 0.08120983824506979,
  height: 0.9262452107279693}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
