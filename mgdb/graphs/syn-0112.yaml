id: syn-0112
topology: ARM+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 2
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.2372502122961781, volume: 0.0926865671641791, height: 0.6680296834772074}
- {id: 1, label: LEG_A, length: 0.2055851914361139, volume: 0.08761194029850744, height: 0.17387081107333657}
- {id: 2, label: BODY_LEGS, length: 0.22620750889468863, volume: 0.6067164179104477,
  height: 0.5776162350446766}
- {id: 3, label: LEG_B, length: 0.22684230402445363, volume: 0.0871641791044776, height: 0.15992730577010444}
- {id: 4, label: HEAD, length: 0.10411478334856579, volume: 0.12582089552238804, height: 0.9007824726134587}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
