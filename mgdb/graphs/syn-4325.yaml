id: syn-4325
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 510
nodes:
- {id: 0, label: LEG_B, length: 0.06148488142354304, volume: 0.04293313069908815,
  height: 0.2631578947368421}
- {id: 1, label: LEG_A, length: 0.07514437112704545, volume: 0.04166666666666667,
  height: 0.1264619883040936}
- {id: 2, label: HEAD_UPARM, length: 0.10956617129211614, volume: 0.17046605876393112,
  height: 0.8945433436532507}
- {id: 3, label: ARM_B, length: 0.13148586654445574, volume: 0.07712765957446809,
  height: 0.6767178362573099}
- {id: 4, label: UNLABELED, length: 0.038822691957044846, volume: 0.005699088145896657,
  height: 0.21856725146198824}
- {id: 5, label: BODY_LEGS, length: 0.24042625451078886, volume: 0.485435663627153,
  height: 0.5588754873294346}
- {id: 6, label: LEG_A, length: 0.047973494338765715, volume: 0.031028368794326248,
  height: 0.27694235588972427}
- {id: 7, label: ARM_A, length: 0.1744538160622079, volume: 0.0921985815602837, height: 0.7135526315789473}
- {id: 8, label: LEG_B, length: 0.034971885891607754, volume: 0.023809523809523815,
  height: 0.025584795321637422}
- {id: 9, label: LEG_A, length: 0.08567056685242459, volume: 0.029635258358662618,
  height: 0.1510025062656641}
edges:
- [0, 1]
- [0, 4]
- [0, 5]
- [0, 6]
- [1, 4]
- [1, 8]
- [1, 9]
- [2, 3]
- [2, 5]
- [2, 7]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 9]
- [5, 6]
- [5, 7]
- [6, 9]
- [8, 9]
