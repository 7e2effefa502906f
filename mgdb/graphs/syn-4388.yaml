id: syn-4388
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1260
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1260
nodes:
- {id: 0, label: ARM_A, length: 0.1650609027355598, volume: 0.1024498886414254, height: 0.849380504552918}
- {id: 1, label: LEG_A, length: 0.2105233877256326, volume: 0.15197170182104022, height: 0.22244422244422238}
- {id: 2, label: BODY_LEGS, length: 0.14844863854540005, volume: 0.37848814358705624,
  height: 0.63668430335097}
- {id: 3, label: BODY, length: 0.016096049975937186, volume: 0.012052928075461811,
  height: 0.8297258297258298}
- {id: 4, label: HEAD, length: 0.07264945125372217, volume: 0.111358574610245, height: 0.922077922077922}
- {id: 5, label: LEG_B, length: 0.23372642644642325, volume: 0.16598978121315341,
  height: 0.2123225611597704}
- {id: 6, label: ARM_B, length: 0.15349514331732494, volume: 0.07768898205161798,
  height: 0.8396603396603399}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
