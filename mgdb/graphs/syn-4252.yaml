id: syn-4252
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 660
nodes:
- {id: 0, label: ARM_B, length: 0.15786349503542485, volume: 0.10658064516129032,
  height: 0.6501693916629842}
- {id: 1, label: UNLABELED, length: 0.025588303850606793, volume: 0.0009032258064516128,
  height: 0.44109589041095887}
- {id: 2, label: BODY, length: 0.014086623734539727, volume: 0.012387096774193548,
  height: 0.8051750380517504}
- {id: 3, label: HEAD, length: 0.0655551899845571, volume: 0.11070967741935483, height: 0.9109589041095889}
- {id: 4, label: LOWBODY, length: 0.06839485204965734, volume: 0.0544516129032258,
  height: 0.6445381102915348}
- {id: 5, label: LOWBODY, length: 0.07905224617963037, volume: 0.18554838709677418,
  height: 0.678082191780822}
- {id: 6, label: LEG_B, length: 0.2200341127844172, volume: 0.22451612903225804, height: 0.2729348277293484}
- {id: 7, label: ARM_A, length: 0.12874212911858926, volume: 0.08696774193548387,
  height: 0.7385844748858448}
- {id: 8, label: LEG_A, length: 0.24068304726257747, volume: 0.21793548387096773,
  height: 0.2802378676860996}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [2, 3]
- [2, 5]
- [2, 7]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 8]
