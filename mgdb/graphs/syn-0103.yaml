id: syn-0103
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.20267312187538075, volume: 0.09770826881387429,
  height: 0.821917808219178}
- {id: 1, label: LEG_A, length: 0.16076229864397518, volume: 0.07835243109321773,
  height: 0.13452757288373726}
- {id: 2, label: BODY_LEGS, length: 0.19385600074090226, volume: 0.5363889749148344,
  height: 0.5408272898200376}
- {id: 3, label: LEG_B, length: 0.1457961292281674, volume: 0.06457107463611025, height: 0.15774180157741796}
- {id: 4, label: BODY, length: 0.017378093108681873, volume: 0.011768349334159186,
  height: 0.7823439878234397}
- {id: 5, label: HEAD, length: 0.09082691530645301, volume: 0.11133477856921649, height: 0.9035007610350078}
- {id: 6, label: ARM_A, length: 0.1887074410964395, volume: 0.0998761226385878, height: 0.8371385083713851}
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
