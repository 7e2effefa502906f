id: syn-3880
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1170
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1170
nodes:
- {id: 0, label: LEG_B, length: 0.22286649346973417, volume: 0.1700478097945471, height: 0.30387931034482757}
- {id: 1, label: BODY_LEGS, length: 0.12817000054501768, volume: 0.3579273807985528,
  height: 0.7965927750410507}
- {id: 2, label: LEG_A, length: 0.1920772959649508, volume: 0.15221604858508853, height: 0.3625914315569488}
- {id: 3, label: ARM_B, length: 0.18252404711356912, volume: 0.10996252745832796,
  height: 0.8336801426872771}
- {id: 4, label: ARM_A, length: 0.19759888304464088, volume: 0.09445664814575526,
  height: 0.7937769396551724}
- {id: 5, label: HEAD, length: 0.07676327986208727, volume: 0.1153895852177284, height: 0.9772988505747127}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
