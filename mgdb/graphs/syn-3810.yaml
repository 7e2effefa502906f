id: syn-3810
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1800
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1800
nodes:
- {id: 0, label: ARM_A, length: 0.1503708336327137, volume: 0.09934707463833058, height: 0.7260435038212818}
- {id: 1, label: LEG_A, length: 0.2509998111186592, volume: 0.12994494943029064, height: 0.2102102102102102}
- {id: 2, label: BODY_ARM, length: 0.11945915258203055, volume: 0.2611701446677762,
  height: 0.709419295839049}
- {id: 3, label: HEAD_UPARM, length: 0.09405721566085508, volume: 0.16182307002944568,
  height: 0.9074074074074074}
- {id: 4, label: LEG_B, length: 0.23419570832428319, volume: 0.1261042120087057, height: 0.22222222222222218}
- {id: 5, label: BODY_LEGS, length: 0.09386295458047642, volume: 0.17680194597362697,
  height: 0.512639623750735}
- {id: 6, label: LOWARM_A, length: 0.05705432410098178, volume: 0.044808603251824355,
  height: 0.6008230452674898}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]
