id: syn-4138
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 360
nodes:
- {id: 0, label: LEG_A, length: 0.203100610925605, volume: 0.15043432482232166, height: 0.19204339963833642}
- {id: 1, label: ARM_A, length: 0.18967661223841448, volume: 0.10765991050276388,
  height: 0.8746835443037974}
- {id: 2, label: BODY_LEGS, length: 0.14301164776604422, volume: 0.37891550408002106,
  height: 0.5696202531645568}
- {id: 3, label: LEG_B, length: 0.19446275608889993, volume: 0.14464332719136613,
  height: 0.18565400843881852}
- {id: 4, label: BODY, length: 0.012670626485915524, volume: 0.01816267438799684,
  height: 0.7468354430379746}
- {id: 5, label: HEAD, length: 0.08063210764682122, volume: 0.11634640694919715, height: 0.8408679927667269}
- {id: 6, label: ARM_B, length: 0.17644563884829975, volume: 0.08383785206633323,
  height: 0.8648282097649187}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
