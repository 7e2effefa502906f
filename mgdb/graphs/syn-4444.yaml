id: syn-4444
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2940
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2940
nodes:
- {id: 0, label: UNLABELED, length: 0.05149025219380926, volume: 0.0062375249500997995,
  height: 0.8344017094017094}
- {id: 1, label: BODY, length: 0.04324526427820213, volume: 0.0218313373253493, height: 0.8125763125763125}
- {id: 2, label: LEG_B, length: 0.22041684693891458, volume: 0.14957584830339318,
  height: 0.21926364234056536}
- {id: 3, label: ARM_B, length: 0.14129805550804203, volume: 0.10229540918163671,
  height: 0.7495726495726494}
- {id: 4, label: BODY_LEGS, length: 0.14110683287687883, volume: 0.3498003992015968,
  height: 0.6217948717948718}
- {id: 5, label: ARM_A, length: 0.06614977690815053, volume: 0.062499999999999986,
  height: 0.7816627816627816}
- {id: 6, label: LEG_A, length: 0.22201362105350977, volume: 0.16042914171656686,
  height: 0.22596153846153844}
- {id: 7, label: UNLABELED, length: 0.015666226461189734, volume: 0.009855289421157683,
  height: 0.7977207977207978}
- {id: 8, label: HEAD, length: 0.07723233327157884, volume: 0.11639221556886226, height: 0.9099715099715099}
- {id: 9, label: LOWBODY, length: 0.02138079050972418, volume: 0.02108283433133732,
  height: 0.7980769230769231}
edges:
- [0, 1]
- [0, 5]
- [1, 5]
- [1, 9]
- [2, 4]
- [2, 6]
- [3, 7]
- [3, 8]
- [4, 6]
- [4, 7]
- [4, 9]
- [5, 9]
- [7, 8]
- [7, 9]
