id: syn-3850
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 360
nodes:
- {id: 0, label: LEG_A, length: 0.2670398444764592, volume: 0.2596439169139466, height: 0.29222123632061525}
- {id: 1, label: LOWBODY, length: 0.06426282464369394, volume: 0.15969786889668197,
  height: 0.6884057971014493}
- {id: 2, label: LEG_B, length: 0.21110814772561323, volume: 0.23725384407876993,
  height: 0.396845694799659}
- {id: 3, label: BODY, length: 0.02343221396095857, volume: 0.03884542756946319, height: 0.7777777777777778}
- {id: 4, label: ARM_B, length: 0.17940363501741383, volume: 0.10493660642028596,
  height: 0.7139023081052065}
- {id: 5, label: ARM_A, length: 0.1611400266294136, volume: 0.08092797410304829, height: 0.7706208624083021}
- {id: 6, label: HEAD, length: 0.09361330754644763, volume: 0.11869436201780417, height: 0.9054520358868186}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
