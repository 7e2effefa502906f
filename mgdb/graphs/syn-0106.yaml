id: syn-0106
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23395760153741668, volume: 0.24203326597233019,
  height: 0.29668949771689496}
- {id: 1, label: ARM_B, length: 0.18217789235083964, volume: 0.0994870200528525, height: 0.790543526292532}
- {id: 2, label: BODY, length: 0.08744687033917783, volume: 0.24685216850614022, height: 0.6715014773032502}
- {id: 3, label: HEAD, length: 0.08820407776173622, volume: 0.10943572205813773, height: 0.9031963470319635}
- {id: 4, label: LEG_A, length: 0.2238758830616573, volume: 0.2280429037773978, height: 0.27408397371644944}
- {id: 5, label: ARM_A, length: 0.18433767494917241, volume: 0.07414891963314163,
  height: 0.733112895606991}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
