id: syn-4078
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 210
nodes:
- {id: 0, label: LEG_B, length: 0.28024363686259224, volume: 0.20118194392053312,
  height: 0.25322481572481564}
- {id: 1, label: LOWARM_A, length: 0.0707350459384005, volume: 0.06412674462466993,
  height: 0.5304054054054054}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.12799818097454851, volume: 0.21828240915377844,
  height: 0.8716216216216216}
- {id: 3, label: BODY_ARM, length: 0.09361707103672061, volume: 0.18533886583679113,
  height: 0.6481981981981981}
- {id: 4, label: ARM_A, length: 0.13636446970074317, volume: 0.11454796931975354,
  height: 0.6925675675675675}
- {id: 5, label: LEG_A, length: 0.2910415954869948, volume: 0.21652206714447375, height: 0.2707416719044626}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
