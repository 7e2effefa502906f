id: syn-4507
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3975
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3975
nodes:
- {id: 0, label: UNLABELED, length: 0.018890258975776418, volume: 0.000781725006514375,
  height: 0.9662162162162162}
- {id: 1, label: ARM_B, length: 0.17050258443689134, volume: 0.11065751758881263,
  height: 0.7729396062729397}
- {id: 2, label: HEAD, length: 0.11530556857996828, volume: 0.12090680100755667, height: 0.7650900900900899}
- {id: 3, label: UNLABELED, length: 0.02344622967381486, volume: 0.0010423000086858334,
  height: 0.9729729729729729}
- {id: 4, label: UNLABELED, length: 0.03322454725351442, volume: 0.00469035003908625,
  height: 0.9376876876876877}
- {id: 5, label: BODY, length: 0.018078632911108696, volume: 0.013028750108572917,
  height: 0.632132132132132}
- {id: 6, label: ARM_A, length: 0.12467021132959938, volume: 0.0720924172674368, height: 0.7650900900900899}
- {id: 7, label: BODY_LEGS, length: 0.1638006719409913, volume: 0.4487101537392512,
  height: 0.4537871204537871}
- {id: 8, label: LEG_B, length: 0.16427126805641773, volume: 0.11890905932424216,
  height: 0.1658324991658325}
- {id: 9, label: LEG_A, length: 0.16781002684191743, volume: 0.10918092590984105,
  height: 0.1332293832293832}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 5]
- [1, 7]
- [2, 4]
- [2, 5]
- [2, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
