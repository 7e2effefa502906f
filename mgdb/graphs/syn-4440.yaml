id: syn-4440
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2820
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2820
nodes:
- {id: 0, label: UNLABELED, length: 0.026004172633211226, volume: 0.0007726980038634901,
  height: 0.8075949367088607}
- {id: 1, label: ARM_B, length: 0.14058810953725875, volume: 0.07598197037990986,
  height: 0.8011603375527426}
- {id: 2, label: LEG_A, length: 0.20234299221631585, volume: 0.1614938828074694, height: 0.21276371308016873}
- {id: 3, label: LEG_B, length: 0.19894663997482961, volume: 0.15788795878943981,
  height: 0.21659634317862161}
- {id: 4, label: LOWBODY, length: 0.05380548454107299, volume: 0.032582099162910494,
  height: 0.7436708860759492}
- {id: 5, label: BODY_LEGS, length: 0.11396561646671027, volume: 0.34204764971023827,
  height: 0.620168776371308}
- {id: 6, label: ARM_A, length: 0.17050177626598467, volume: 0.10611719253058598,
  height: 0.8675250982103884}
- {id: 7, label: BODY, length: 0.02269376880085856, volume: 0.018931101094655504,
  height: 0.8022151898734178}
- {id: 8, label: HEAD, length: 0.07115143956375819, volume: 0.10418544752092725, height: 0.9113924050632911}
edges:
- [0, 1]
- [1, 7]
- [1, 8]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 7]
- [7, 8]
