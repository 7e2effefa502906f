id: syn-2174
topology: ARM+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 0
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.18985415590748475, volume: 0.1677916360968452, height: 0.7485233984552477}
- {id: 1, label: LEG_A, length: 0.22341953531391634, volume: 0.18650036683785767,
  height: 0.3100229282672781}
- {id: 2, label: HEAD, length: 0.07842902708198049, volume: 0.12670579603815113, height: 0.9235412474849096}
- {id: 3, label: BODY, length: 0.05747900793184767, volume: 0.08151137197358768, height: 0.7610850286906624}
- {id: 4, label: LOWBODY, length: 0.030365909555543972, volume: 0.05157740278796772,
  height: 0.6545383411580595}
- {id: 5, label: ARM_A, length: 0.19437664175775765, volume: 0.1785766691122524, height: 0.8178142931664059}
- {id: 6, label: LEG_A, length: 0.22607572245146904, volume: 0.20733675715333824,
  height: 0.2901102265768524}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [0, 6]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
