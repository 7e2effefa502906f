id: syn-4174
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_B, length: 0.17100203614638013, volume: 0.10609659540775931,
  height: 0.7364383561643837}
- {id: 1, label: LEG_B, length: 0.2226121615777907, volume: 0.18368962787015045, height: 0.2525465402177731}
- {id: 2, label: BODY, length: 0.11071205930022143, volume: 0.28252837160200583, height: 0.6376712328767123}
- {id: 3, label: LEG_A, length: 0.24150838243217662, volume: 0.222486144101346, height: 0.24824590711660538}
- {id: 4, label: HEAD, length: 0.09226515275478926, volume: 0.12074425969912907, height: 0.896404109589041}
- {id: 5, label: ARM_A, length: 0.1619002077886419, volume: 0.08445500131960941, height: 0.7156164383561644}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
