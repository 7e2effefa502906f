id: syn-4455
topology: BODY+BODY_ARM+BODY_LEGS+BODY_UPARM+HEAD_BODY_UPARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 270
nodes:
- {id: 0, label: LOWARM_A, length: 0.11254207861883353, volume: 0.07828251400124456,
  height: 0.565}
- {id: 1, label: LEG_B, length: 0.19606642864064605, volume: 0.10964530180460487,
  height: 0.16315412186379927}
- {id: 2, label: BODY, length: 0.02427205819081695, volume: 0.024891101431238336,
  height: 0.5666666666666667}
- {id: 3, label: BODY_UPARM, length: 0.08891765892911918, volume: 0.15121344119477287,
  height: 0.68}
- {id: 4, label: BODY_LEGS, length: 0.09559109001741563, volume: 0.19228375855631613,
  height: 0.4593650793650794}
- {id: 5, label: LEG_A, length: 0.2058827976779655, volume: 0.10416925948973244, height: 0.16444444444444437}
- {id: 6, label: BODY_ARM, length: 0.16302523079909614, volume: 0.13366521468574985,
  height: 0.6423188405797099}
- {id: 7, label: HEAD_BODY_UPARMS, length: 0.11370265712610712, volume: 0.20584940883634104,
  height: 0.8866666666666667}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 6]
- [6, 7]
