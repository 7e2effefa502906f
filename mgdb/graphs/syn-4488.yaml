id: syn-4488
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 555
nodes:
- {id: 0, label: LEG_A, length: 0.15413836535995934, volume: 0.09623467600700523,
  height: 0.187683284457478}
- {id: 1, label: LEG_A, length: 0.13216721698898135, volume: 0.074430823117338, height: 0.2016129032258064}
- {id: 2, label: LEG_B, length: 0.01954110188595901, volume: 0.024168126094570926,
  height: 0.024193548387096763}
- {id: 3, label: BODY_LEGS, length: 0.18632034370481315, volume: 0.4263572679509632,
  height: 0.564516129032258}
- {id: 4, label: BODY, length: 0.027785012241594832, volume: 0.03528896672504378,
  height: 0.799731182795699}
- {id: 5, label: ARM_A, length: 0.18901160515507034, volume: 0.12276707530647984,
  height: 0.7064516129032259}
- {id: 6, label: ARM_B, length: 0.1987764880377679, volume: 0.08922942206654991, height: 0.7465702632554692}
- {id: 7, label: HEAD, length: 0.09225986662585411, volume: 0.13152364273204903, height: 0.9098428453267163}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
