id: syn-4649
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2445
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2445
nodes:
- {id: 0, label: BODY_LEGS, length: 0.15906103290227833, volume: 0.32674435757486353,
  height: 0.6022608954335862}
- {id: 1, label: LEG_B, length: 0.22616194549984092, volume: 0.14050744947632393,
  height: 0.20646689321388118}
- {id: 2, label: ARM_B, length: 0.16341311530846925, volume: 0.11631509072134533,
  height: 0.6862650602409638}
- {id: 3, label: LEG_A, length: 0.21714600618431606, volume: 0.1584304469685794, height: 0.23471664435519857}
- {id: 4, label: BODY, length: 0.030151555732769317, volume: 0.03326449328809559,
  height: 0.793574297188755}
- {id: 5, label: HEAD_UPARM, length: 0.08383588123510664, volume: 0.1496533412007671,
  height: 0.9096385542168676}
- {id: 6, label: ARM_A, length: 0.12023046313721936, volume: 0.07508482077002508,
  height: 0.6956715751896475}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
