id: syn-4211
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 300
nodes:
- {id: 0, label: LOWARM_A, length: 0.04883988763537465, volume: 0.010933229207340881,
  height: 0.7335680751173709}
- {id: 1, label: ARM_B, length: 0.05760656810412816, volume: 0.07431992711180528,
  height: 0.7441314553990609}
- {id: 2, label: UNLABELED, length: 0.06470503362807209, volume: 0.009371339320577899,
  height: 0.6171100678142931}
- {id: 3, label: UNLABELED, length: 0.022987684348604178, volume: 0.0024729923207080567,
  height: 0.6901408450704226}
- {id: 4, label: ARM_A, length: 0.06000658586433802, volume: 0.0792659117532214, height: 0.6844027125717268}
- {id: 5, label: BODY, length: 0.030086149872548085, volume: 0.018612521150592216,
  height: 0.7464788732394365}
- {id: 6, label: HEAD_BODY_UPARMS, length: 0.10111756921639121, volume: 0.19836001561889885,
  height: 0.8873239436619719}
- {id: 7, label: LOWBODY, length: 0.08911123382623799, volume: 0.14824938175191982,
  height: 0.6330805344889853}
- {id: 8, label: LEG_B, length: 0.2570914241718981, volume: 0.22230899388259795, height: 0.2613849765258216}
- {id: 9, label: LEG_A, length: 0.2684478633324075, volume: 0.23610568788233763, height: 0.2744131455399061}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
