id: syn-4212
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 330
nodes:
- {id: 0, label: UNLABELED, length: 0.02689058493893028, volume: 0.0010859237138591013,
  height: 0.5342105263157895}
- {id: 1, label: ARM_A, length: 0.1546604115628252, volume: 0.08741685896565767, height: 0.6993177387914229}
- {id: 2, label: BODY, length: 0.012087042107488991, volume: 0.01588163431518936,
  height: 0.7763157894736842}
- {id: 3, label: HEAD, length: 0.09286695066340414, volume: 0.11415773041943804, height: 0.8947368421052632}
- {id: 4, label: LOWBODY, length: 0.07472185879658448, volume: 0.19343016153115244,
  height: 0.6644736842105263}
- {id: 5, label: ARM_B, length: 0.17083673346182882, volume: 0.09827609610424869,
  height: 0.7704678362573099}
- {id: 6, label: LEG_A, length: 0.21959987300345116, volume: 0.24704764490294556,
  height: 0.3092105263157895}
- {id: 7, label: LEG_B, length: 0.24833654546548697, volume: 0.24270395004750916,
  height: 0.2888888888888888}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
