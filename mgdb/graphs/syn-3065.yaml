id: syn-3065
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.015451411326970779, volume: 0.0007810669374365383,
  height: 0.8499999999999999}
- {id: 1, label: ARM_B, length: 0.17064667051929042, volume: 0.10161680856049363,
  height: 0.8607638888888888}
- {id: 2, label: UNLABELED, length: 0.014266963454772037, volume: 0.0003124267749746153,
  height: 0.859375}
- {id: 3, label: BODY, length: 0.05957291543601205, volume: 0.1526985862688432, height: 0.7006410256410256}
- {id: 4, label: HEAD, length: 0.10423471142039502, volume: 0.12512692337733342, height: 0.9179347826086957}
- {id: 5, label: ARM_A, length: 0.17100582516694884, volume: 0.10146059517300632,
  height: 0.8607638888888889}
- {id: 6, label: BODY_LEGS, length: 0.2519979367622438, volume: 0.320393657736468,
  height: 0.29523809523809524}
- {id: 7, label: LEG_A, length: 0.18310519113162435, volume: 0.19682886823400764,
  height: 0.47398373983739833}
- {id: 8, label: UNLABELED, length: 0.014266963454772042, volume: 0.0003124267749746153,
  height: 0.859375}
- {id: 9, label: UNLABELED, length: 0.015451411326970779, volume: 0.0004686401624619229,
  height: 0.8499999999999999}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [5, 8]
- [5, 9]
- [6, 7]
- [8, 9]
