id: syn-3816
topology: ARM*2+BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1980
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1980
nodes:
- {id: 0, label: ARM_A, length: 0.14689317209278063, volume: 0.08243500317057705,
  height: 0.6654456654456653}
- {id: 1, label: BODY_LEGS, length: 0.16183730646468997, volume: 0.32606214331008243,
  height: 0.5834976988823142}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.11021356448276633, volume: 0.2091312618896639,
  height: 0.8910256410256407}
- {id: 3, label: LEG_A, length: 0.22574330160689238, volume: 0.13734939759036144,
  height: 0.20586080586080585}
- {id: 4, label: BODY, length: 0.016866924959463563, volume: 0.028788839568801523,
  height: 0.7663817663817664}
- {id: 5, label: LEG_B, length: 0.22092885565575235, volume: 0.13214965123652506,
  height: 0.20732600732600734}
- {id: 6, label: ARM_B, length: 0.11751687473765474, volume: 0.08408370323398857,
  height: 0.6525892408245348}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 4]
- [3, 5]
- [4, 6]
