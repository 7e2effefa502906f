id: syn-4128
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 270
nodes:
- {id: 0, label: LEG_A, length: 0.23433401877169815, volume: 0.24834437086092717,
  height: 0.28755998523440385}
- {id: 1, label: ARM_A, length: 0.19686849946306087, volume: 0.10490066225165563,
  height: 0.8830409356725144}
- {id: 2, label: BODY, length: 0.08076796569674627, volume: 0.18450331125827812, height: 0.7074829931972789}
- {id: 3, label: LEG_B, length: 0.22818150235995321, volume: 0.24450331125827812,
  height: 0.30728530728530723}
- {id: 4, label: HEAD, length: 0.07617316514914378, volume: 0.12026490066225166, height: 0.9316239316239318}
- {id: 5, label: ARM_B, length: 0.1836748485593977, volume: 0.09748344370860927, height: 0.8426303854875282}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
