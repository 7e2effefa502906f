id: syn-3779
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 900
nodes:
- {id: 0, label: ARM_B, length: 0.15732568625851512, volume: 0.09674912576091181,
  height: 0.7299029799029798}
- {id: 1, label: LEG_B, length: 0.247708343783735, volume: 0.23183525450071238, height: 0.253623188405797}
- {id: 2, label: HEAD, length: 0.07888983289802626, volume: 0.11773086387773607, height: 0.9118404118404119}
- {id: 3, label: LOWBODY, length: 0.09285828264402335, volume: 0.20878124595259684,
  height: 0.6686373873873873}
- {id: 4, label: BODY, length: 0.02083462474507638, volume: 0.013210723999481934,
  height: 0.7972972972972973}
- {id: 5, label: LEG_A, length: 0.2674509631630338, volume: 0.23209428830462375, height: 0.2600153344834195}
- {id: 6, label: ARM_A, length: 0.1349322665075903, volume: 0.09959849760393732, height: 0.7276822276822275}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 6]
