id: syn-3838
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2730
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2730
nodes:
- {id: 0, label: UNLABELED, length: 0.029893043972529218, volume: 0.0015366884364195158,
  height: 0.568421052631579}
- {id: 1, label: ARM_B, length: 0.11713043642746691, volume: 0.08503009348187987,
  height: 0.6578947368421054}
- {id: 2, label: LEG_B, length: 0.2469496322049124, volume: 0.23024715072352414, height: 0.26413255360623766}
- {id: 3, label: LOWBODY, length: 0.05673269492401165, volume: 0.12152644384684338,
  height: 0.6307814992025518}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.11126188847976685, volume: 0.20028172621334356,
  height: 0.8747807017543858}
- {id: 5, label: BODY, length: 0.02266605023499701, volume: 0.023306441285695992,
  height: 0.719298245614035}
- {id: 6, label: LEG_A, length: 0.28183587239167884, volume: 0.23613778972979896,
  height: 0.25358037952022916}
- {id: 7, label: ARM_A, length: 0.13353038136463702, volume: 0.10193366628249456,
  height: 0.6852548036758564}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
