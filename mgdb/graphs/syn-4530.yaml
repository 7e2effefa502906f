id: syn-4530
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 375
nodes:
- {id: 0, label: ARM_B, length: 0.18305951858608555, volume: 0.11648112951398316,
  height: 0.726417824074074}
- {id: 1, label: LEG_B, length: 0.21871545733643755, volume: 0.24110779256041273,
  height: 0.23682336182336192}
- {id: 2, label: LOWBODY, length: 0.08752394192114758, volume: 0.19938455968865962,
  height: 0.5770502645502646}
- {id: 3, label: BODY, length: 0.02340112704878055, volume: 0.028509367363562316,
  height: 0.7025462962962964}
- {id: 4, label: HEAD, length: 0.07217991000023784, volume: 0.11946782514254684, height: 0.8121141975308641}
- {id: 5, label: LEG_A, length: 0.2207693114055036, volume: 0.21060729477780796, height: 0.2604166666666666}
- {id: 6, label: ARM_A, length: 0.1943507337018073, volume: 0.08444203095302742, height: 0.8781928480204343}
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
