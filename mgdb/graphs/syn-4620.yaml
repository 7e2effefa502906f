id: syn-4620
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1725
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1725
nodes:
- {id: 0, label: LEG_A, length: 0.17754284885746405, volume: 0.1481023421195022, height: 0.19763513513513514}
- {id: 1, label: ARM_B, length: 0.16028393260666648, volume: 0.10481564504908403,
  height: 0.8045194892473119}
- {id: 2, label: BODY_LEGS, length: 0.14831877020380058, volume: 0.3781402179794388,
  height: 0.5314180107526881}
- {id: 3, label: HEAD, length: 0.08779210985051944, volume: 0.12328978897735178, height: 0.7913925438596492}
- {id: 4, label: ARM_A, length: 0.17387450310512215, volume: 0.10450645435572388,
  height: 0.82080078125}
- {id: 5, label: LEG_B, length: 0.1825701762536848, volume: 0.13728066785189766, height: 0.17343749999999997}
- {id: 6, label: UNLABELED, length: 0.023552620490791043, volume: 0.0010821674267604544,
  height: 0.9874999999999998}
- {id: 7, label: UNLABELED, length: 0.015107428377052512, volume: 0.0015459534668006494,
  height: 0.9644097222222222}
- {id: 8, label: UNLABELED, length: 0.030957610254898904, volume: 0.0012367627734405195,
  height: 0.9531249999999999}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 7]
- [1, 8]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [6, 7]
- [7, 8]
