id: syn-4114
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 750
nodes:
- {id: 0, label: LEG_B, length: 0.12915355572011739, volume: 0.056966022483263865,
  height: 0.12364864864864863}
- {id: 1, label: BODY_LEGS, length: 0.2839870911505863, volume: 0.5707970190728812,
  height: 0.5004714016341925}
- {id: 2, label: ARM_B, length: 0.1983917129711065, volume: 0.09309081722874828, height: 0.7396235521235522}
- {id: 3, label: LEG_A, length: 0.12681725695601534, volume: 0.055450296829607185,
  height: 0.08751608751608753}
- {id: 4, label: HEAD, length: 0.0849737808215582, volume: 0.11115321460149047, height: 0.9107142857142856}
- {id: 5, label: ARM_A, length: 0.1766766023806164, volume: 0.11254262978400911, height: 0.7502815315315315}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
