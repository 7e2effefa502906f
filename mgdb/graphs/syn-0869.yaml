id: syn-0869
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24243883724346818, volume: 0.2314847314847315, height: 0.2811217510259918}
- {id: 1, label: ARM_A, length: 0.18233196117530537, volume: 0.11205686205686205,
  height: 0.7960784313725491}
- {id: 2, label: BODY, length: 0.08656167985304354, volume: 0.18655668655668656, height: 0.6911764705882353}
- {id: 3, label: LEG_A, length: 0.24222703426154926, volume: 0.2413127413127413, height: 0.3011204481792717}
- {id: 4, label: ARM_A, length: 0.028441799866817916, volume: 0.04212004212004212,
  height: 0.8308823529411765}
- {id: 5, label: HEAD, length: 0.06044615437811227, volume: 0.11802386802386804, height: 0.9338235294117648}
- {id: 6, label: ARM_B, length: 0.15755253322170337, volume: 0.06844506844506844,
  height: 0.8518907563025211}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
