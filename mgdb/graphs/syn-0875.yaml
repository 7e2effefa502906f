id: syn-0875
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.2005919890148287, volume: 0.12714298146375425, height: 0.8179434564523484}
- {id: 1, label: LEG_B, length: 0.2292600698067628, volume: 0.22452354016186576, height: 0.25}
- {id: 2, label: LOWBODY, length: 0.09354322278406214, volume: 0.2081629101035593,
  height: 0.5528100775193798}
- {id: 3, label: LEG_A, length: 0.24743572464804817, volume: 0.2354016186580802, height: 0.23255813953488366}
- {id: 4, label: BODY, length: 0.01951436704704917, volume: 0.018188147245670524,
  height: 0.6627906976744186}
- {id: 5, label: HEAD, length: 0.0709662312721842, volume: 0.10999912975372028, height: 0.7552176505664878}
- {id: 6, label: ARM_A, length: 0.138688395427065, volume: 0.07658167261334957, height: 0.6249119097956308}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
