id: syn-3905
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2040
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2040
nodes:
- {id: 0, label: LEG_B, length: 0.23995949672817504, volume: 0.2480218281036835, height: 0.24958723170060526}
- {id: 1, label: LEG_A, length: 0.2440935161028065, volume: 0.24010914051841745, height: 0.23327305605786613}
- {id: 2, label: BODY, length: 0.07880017150243955, volume: 0.20081855388813097, height: 0.6265822784810127}
- {id: 3, label: ARM_B, length: 0.17028192538342055, volume: 0.09195088676671213,
  height: 0.8449367088607594}
- {id: 4, label: UNLABELED, length: 0.012587326268578596, volume: 0.008321964529331514,
  height: 0.7341772151898733}
- {id: 5, label: HEAD, length: 0.09408867450821115, volume: 0.12564802182810367, height: 0.8544303797468353}
- {id: 6, label: ARM_A, length: 0.16018888950636867, volume: 0.08512960436562074,
  height: 0.8424268878219118}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
