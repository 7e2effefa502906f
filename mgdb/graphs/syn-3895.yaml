id: syn-3895
topology: ARM+BODY+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1620
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1620
nodes:
- {id: 0, label: ARM_A, length: 0.14899590669702256, volume: 0.10758104094020406,
  height: 0.7120181405895692}
- {id: 1, label: LEG_B, length: 0.25648250458028343, volume: 0.1629859227689526, height: 0.21232256115977044}
- {id: 2, label: HEAD_UPARM, length: 0.0973446515386047, volume: 0.15588273279090792,
  height: 0.9085137085137084}
- {id: 3, label: BODY, length: 0.08623850033350085, volume: 0.19746868138964224, height: 0.5655534941249226}
- {id: 4, label: BODY_UPARM, length: 0.08700666444839882, volume: 0.14529252227818673,
  height: 0.7337662337662338}
- {id: 5, label: LEG_A, length: 0.2359625270999834, volume: 0.16143613586465194, height: 0.2481572481572481}
- {id: 6, label: LOWARM_A, length: 0.08796924530220622, volume: 0.06935296396745447,
  height: 0.6230674087816945}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
