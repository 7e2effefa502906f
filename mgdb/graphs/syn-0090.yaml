id: syn-0090
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 1
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.22451893452474475, volume: 0.22914417887432537,
  height: 0.2782021151586368}
- {id: 1, label: LOWBODY, length: 0.047988360710416386, volume: 0.11873554356206631,
  height: 0.641891891891892}
- {id: 2, label: ARM_B, length: 0.13862531811817178, volume: 0.09113338473400154,
  height: 0.7948284823284824}
- {id: 3, label: LEG_A, length: 0.24127797299073606, volume: 0.2515034695451041, height: 0.3249835201054713}
- {id: 4, label: LOWBODY, length: 0.05322435918684122, volume: 0.03346183500385505,
  height: 0.6743243243243243}
- {id: 5, label: BODY, length: 0.034039310442295065, volume: 0.06538164996144949,
  height: 0.7456563706563707}
- {id: 6, label: HEAD, length: 0.0891645410601521, volume: 0.11287586738627602, height: 0.9047297297297299}
- {id: 7, label: ARM_A, length: 0.17116120296664267, volume: 0.09776407093292212,
  height: 0.7460585585585585}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [2, 6]
- [2, 7]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
