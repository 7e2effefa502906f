id: syn-3380
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 2
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2235558443473558, volume: 0.23276426149544946, height: 0.27281144781144784}
- {id: 1, label: LOWBODY, length: 0.08424213820538272, volume: 0.20427101302718462,
  height: 0.6302609427609428}
- {id: 2, label: LEG_A, length: 0.24336253383202372, volume: 0.24150853607756834,
  height: 0.25143939393939396}
- {id: 3, label: BODY, length: 0.016996638967386596, volume: 0.019867943608351677,
  height: 0.7443181818181819}
- {id: 4, label: ARM_B, length: 0.14033949646459973, volume: 0.08785913984890847,
  height: 0.9015151515151515}
- {id: 5, label: ARM_A, length: 0.1765186835461425, volume: 0.09529474748676464, height: 0.7835081585081586}
- {id: 6, label: HEAD, length: 0.0696246293376155, volume: 0.11468681220629351, height: 0.840909090909091}
- {id: 7, label: UNLABELED, length: 0.018181200100486777, volume: 0.00089227291654274,
  height: 0.9801136363636365}
- {id: 8, label: UNLABELED, length: 0.02717883519900673, volume: 0.002855273332936768,
  height: 0.962121212121212}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [4, 8]
- [7, 8]
