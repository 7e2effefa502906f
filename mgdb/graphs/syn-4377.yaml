id: syn-4377
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 930
nodes:
- {id: 0, label: UNLABELED, length: 0.024597538810863778, volume: 0.0005250032812705079,
  height: 0.8989583333333332}
- {id: 1, label: ARM_A, length: 0.16571120983047688, volume: 0.0866255414096338, height: 0.828858024691358}
- {id: 2, label: UNLABELED, length: 0.01239792067005377, volume: 0.0007875049219057619,
  height: 0.886111111111111}
- {id: 3, label: HEAD, length: 0.08545794584131194, volume: 0.11641947762173514, height: 0.899264705882353}
- {id: 4, label: BODY_LEGS, length: 0.13238208603425636, volume: 0.3823336395852474,
  height: 0.6189102564102564}
- {id: 5, label: ARM_B, length: 0.1840367711960671, volume: 0.09935687098044362, height: 0.8965909090909089}
- {id: 6, label: LEG_A, length: 0.19202366694616463, volume: 0.1513321958262239, height: 0.21388888888888882}
- {id: 7, label: LEG_B, length: 0.20339286067080556, volume: 0.16261976637353984,
  height: 0.21452991452991446}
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
- [4, 6]
- [4, 7]
- [6, 7]
