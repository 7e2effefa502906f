id: syn-2181
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19832483870724965, volume: 0.12689146631845766,
  height: 0.8408444022770397}
- {id: 1, label: HEAD, length: 0.07709156106607787, volume: 0.1284276826177126, height: 0.9111990950226244}
- {id: 2, label: BODY_LEGS, length: 0.2141459382427954, volume: 0.47722559336354564,
  height: 0.5590336134453783}
- {id: 3, label: ARM_A, length: 0.16786073327660184, volume: 0.10069897841616103,
  height: 0.717477375565611}
- {id: 4, label: LEG_B, length: 0.15297686626756138, volume: 0.07988324756125664,
  height: 0.1346153846153846}
- {id: 5, label: LEG_A, length: 0.16025429411437697, volume: 0.0845687072739842, height: 0.13235294117647056}
- {id: 6, label: UNLABELED, length: 0.029345768325336783, volume: 0.002304324448882403,
  height: 0.5323529411764707}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 6]
- [4, 5]
