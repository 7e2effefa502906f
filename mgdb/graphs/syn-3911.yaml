id: syn-3911
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2220
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2220
nodes:
- {id: 0, label: LEG_A, length: 0.2705876618799451, volume: 0.2482056635782331, height: 0.25422297297297297}
- {id: 1, label: BODY, length: 0.07430920097934518, volume: 0.14524337726738878, height: 0.655888030888031}
- {id: 2, label: ARM_A, length: 0.12140691664479786, volume: 0.09708991256687982,
  height: 0.6280405405405405}
- {id: 3, label: LEG_B, length: 0.24541820580886511, volume: 0.23567793292444214,
  height: 0.2794840294840296}
- {id: 4, label: HEAD_UPARM, length: 0.10232417295523154, volume: 0.1699073469920397,
  height: 0.8780227596017068}
- {id: 5, label: ARM_B, length: 0.1859538417318153, volume: 0.10387576667101658, height: 0.8448359073359073}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
