id: syn-3805
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1680
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1680
nodes:
- {id: 0, label: ARM_A, length: 0.13056771482917948, volume: 0.10361477228239592,
  height: 0.7230861244019138}
- {id: 1, label: LEG_A, length: 0.28214478697035444, volume: 0.24677019444081952,
  height: 0.2722039473684211}
- {id: 2, label: BODY, length: 0.018719852272848996, volume: 0.014354691374135456,
  height: 0.7828947368421052}
- {id: 3, label: HEAD, length: 0.08549774453304869, volume: 0.13532559049980425, height: 0.9013157894736841}
- {id: 4, label: LOWBODY, length: 0.08979244045810017, volume: 0.17029883857497063,
  height: 0.6710526315789473}
- {id: 5, label: LEG_B, length: 0.26199455751707185, volume: 0.2208012527730654, height: 0.27911534154535267}
- {id: 6, label: ARM_B, length: 0.13128290341939627, volume: 0.10883466005480881,
  height: 0.6892230576441104}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
