id: syn-4615
topology: ARM*2+BODY+BODY_LEGS+HEAD/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 825
nodes:
- {id: 0, label: BODY_LEGS, length: 0.20642395883846437, volume: 0.1672436939164841,
  height: 0.131578947368421}
- {id: 1, label: BODY_LEGS, length: 0.2147875467685641, volume: 0.45820674062036315,
  height: 0.579870729455217}
- {id: 2, label: LOWBODY, length: 0.027754127599792764, volume: 0.02607221083869144,
  height: 0.8736842105263156}
- {id: 3, label: ARM_A, length: 0.21695922268138274, volume: 0.12817070585741538,
  height: 0.6997493734335838}
- {id: 4, label: ARM_B, length: 0.17938564651851197, volume: 0.08711933865611529,
  height: 0.7215956558061822}
- {id: 5, label: LOWBODY, length: 0.036596996665420725, volume: 0.030735533102522427,
  height: 0.9122807017543859}
- {id: 6, label: BODY, length: 0.037044691848831454, volume: 0.0144845615770508, height: 0.8596491228070176}
- {id: 7, label: HEAD, length: 0.05562582034690892, volume: 0.08768458983960996, height: 0.9537480063795853}
- {id: 8, label: UNLABELED, length: 0.025421988732123108, volume: 0.00028262559174733267,
  height: 0.47514619883040926}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 7]
