id: syn-4392
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1650
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1650
nodes:
- {id: 0, label: LEG_B, length: 0.2658795348249649, volume: 0.2393939393939394, height: 0.2658636897767332}
- {id: 1, label: LOWBODY, length: 0.08803720921667679, volume: 0.1956521739130435,
  height: 0.6694819819819819}
- {id: 2, label: LEG_A, length: 0.25996367549256916, volume: 0.24229249011857712,
  height: 0.2610695802185163}
- {id: 3, label: BODY, length: 0.020818731345666704, volume: 0.02055335968379447,
  height: 0.7961711711711711}
- {id: 4, label: HEAD, length: 0.08885484750014049, volume: 0.1342555994729908, height: 0.9054054054054055}
- {id: 5, label: ARM_B, length: 0.11309412918162856, volume: 0.07483530961791833,
  height: 0.7119932432432432}
- {id: 6, label: ARM_A, length: 0.1633518724383535, volume: 0.0930171277997365, height: 0.7576230076230076}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
