id: syn-4053
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1860
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1860
nodes:
- {id: 0, label: ARM_B, length: 0.18524283562724853, volume: 0.09097679036862355,
  height: 0.8084066471163245}
- {id: 1, label: BODY, length: 0.012332832082888427, volume: 0.014769765421372719,
  height: 0.6515151515151515}
- {id: 2, label: HEAD, length: 0.07687908630287128, volume: 0.11244880228372843, height: 0.7636363636363638}
- {id: 3, label: LEG_B, length: 0.20938109417070164, volume: 0.17314136775474742,
  height: 0.2101275917065391}
- {id: 4, label: BODY_LEGS, length: 0.12695852634710464, volume: 0.3434280749658682,
  height: 0.46906565656565646}
- {id: 5, label: ARM_A, length: 0.1665260598981543, volume: 0.09618964875263745, height: 0.7654127481713687}
- {id: 6, label: LEG_A, length: 0.22267956557103133, volume: 0.1690455504530222, height: 0.19886363636363635}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
