id: syn-1357
topology: ARM+BODY+HEAD_UPARMS_BODY+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 1
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_B, length: 0.11262338364802468, volume: 0.042947202521670606,
  height: 0.6298701298701298}
- {id: 1, label: ARM_A, length: 0.035910517563701734, volume: 0.045442605726293675,
  height: 0.7380952380952379}
- {id: 2, label: BODY, length: 0.035910517563701706, volume: 0.02928815340162858,
  height: 0.7294372294372294}
- {id: 3, label: LEG_B, length: 0.299571280180305, volume: 0.2315471499868663, height: 0.2866353504651376}
- {id: 4, label: LOWARM_A, length: 0.06738901909965957, volume: 0.13199369582348308,
  height: 0.6615505706414797}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.14879075928156202, volume: 0.27685841870239036,
  height: 0.8636363636363635}
- {id: 6, label: LEG_A, length: 0.29980452266304547, volume: 0.24192277383766747,
  height: 0.2941919191919192}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
