id: syn-4286
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 330
nodes:
- {id: 0, label: UNLABELED, length: 0.03340836958150628, volume: 0.0009390931043734908,
  height: 0.5410628019323671}
- {id: 1, label: UNLABELED, length: 0.026668566301306835, volume: 0.0016098738932116986,
  height: 0.5410628019323671}
- {id: 2, label: ARM_B, length: 0.1687033899862106, volume: 0.10504427153206333, height: 0.7076432022084197}
- {id: 3, label: HEAD_UPARM, length: 0.09740883925006565, volume: 0.1666219479474108,
  height: 0.8903985507246378}
- {id: 4, label: BODY, length: 0.06536257978106884, volume: 0.13268044003219748, height: 0.6824769433465085}
- {id: 5, label: LEG_B, length: 0.24474110396146015, volume: 0.2591896968070835, height: 0.29773156899810954}
- {id: 6, label: ARM_A, length: 0.1306771579794088, volume: 0.10477595921652805, height: 0.694271911663216}
- {id: 7, label: LEG_A, length: 0.23302999315897283, volume: 0.22913871746713177,
  height: 0.2993068683049778}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
