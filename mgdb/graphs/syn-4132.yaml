id: syn-4132
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 390
nodes:
- {id: 0, label: LEG_A, length: 0.24846068421532325, volume: 0.24814164076226516,
  height: 0.26677506775067744}
- {id: 1, label: ARM_A, length: 0.1967842592612658, volume: 0.10339235031761049, height: 0.8492929292929293}
- {id: 2, label: LOWBODY, length: 0.07376895774684343, volume: 0.19164751993512635,
  height: 0.6194444444444444}
- {id: 3, label: BODY, length: 0.019166751332063147, volume: 0.02135423705906203,
  height: 0.7399999999999999}
- {id: 4, label: LEG_B, length: 0.23373591432299576, volume: 0.23070685227733473,
  height: 0.22987080103359167}
- {id: 5, label: HEAD, length: 0.07392494654515361, volume: 0.11961075821056899, height: 0.84}
- {id: 6, label: ARM_B, length: 0.15415848657635517, volume: 0.08514664143803216,
  height: 0.8373333333333332}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
