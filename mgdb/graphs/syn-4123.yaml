id: syn-4123
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 120
nodes:
- {id: 0, label: UNLABELED, length: 0.026545400395718493, volume: 0.0010460251046025104,
  height: 0.5666666666666667}
- {id: 1, label: UNLABELED, length: 0.0276757597302274, volume: 0.0020920502092050207,
  height: 0.525}
- {id: 2, label: ARM_A, length: 0.1645032877120508, volume: 0.0890428870292887, height: 0.9723958333333332}
- {id: 3, label: HEAD, length: 0.0603975583913222, volume: 0.10957112970711297, height: 0.9533333333333333}
- {id: 4, label: ARM_B, length: 0.16163988645270397, volume: 0.09714958158995816,
  height: 0.7605363984674327}
- {id: 5, label: BODY, length: 0.015008756375346136, volume: 0.020005230125523014,
  height: 0.8796296296296297}
- {id: 6, label: LOWBODY, length: 0.07435846032503297, volume: 0.17167887029288703,
  height: 0.7587962962962962}
- {id: 7, label: LEG_A, length: 0.2414578588953837, volume: 0.25771443514644354, height: 0.5204545454545455}
- {id: 8, label: LEG_B, length: 0.22841303172221425, volume: 0.25169979079497906,
  height: 0.3109848484848484}
edges:
- [0, 1]
- [0, 4]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
