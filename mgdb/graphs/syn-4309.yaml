id: syn-4309
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 300
nodes:
- {id: 0, label: HEAD_BODY_UPARMS, length: 0.13479358382910886, volume: 0.23872373141978473,
  height: 0.8661971830985914}
- {id: 1, label: ARM_A, length: 0.10931674607547634, volume: 0.07278318810866223,
  height: 0.6885758998435054}
- {id: 2, label: UNLABELED, length: 0.015279498367927793, volume: 0.009097898513582779,
  height: 0.7183098591549296}
- {id: 3, label: BODY, length: 0.04689748584196588, volume: 0.0941824705279344, height: 0.647887323943662}
- {id: 4, label: ARM_B, length: 0.1544449238190387, volume: 0.10955920041004615, height: 0.6129577464788734}
- {id: 5, label: LEG_A, length: 0.27335508927434365, volume: 0.2365453613531522, height: 0.2712016781540305}
- {id: 6, label: LEG_B, length: 0.26591267279213887, volume: 0.23910814966683752,
  height: 0.3028169014084507}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
