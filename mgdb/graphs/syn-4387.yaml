id: syn-4387
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1500
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1500
nodes:
- {id: 0, label: ARM_B, length: 0.17182265160349872, volume: 0.10343901128425578,
  height: 0.8377976190476191}
- {id: 1, label: BODY, length: 0.020292688859606455, volume: 0.019881783987103708,
  height: 0.7427083333333332}
- {id: 2, label: HEAD, length: 0.07622273364158412, volume: 0.11096184846856529, height: 0.8562499999999998}
- {id: 3, label: ARM_A, length: 0.14675476145336752, volume: 0.07401934443847394,
  height: 0.7898148148148149}
- {id: 4, label: LEG_B, length: 0.23542562762861674, volume: 0.25080601826974747,
  height: 0.2509259259259258}
- {id: 5, label: LOWBODY, length: 0.07981819361917529, volume: 0.1923696937130575,
  height: 0.625}
- {id: 6, label: LEG_A, length: 0.24257570991385818, volume: 0.24758194519075766,
  height: 0.23524305555555555}
- {id: 7, label: UNLABELED, length: 0.02708763328029285, volume: 0.0009403546480386888,
  height: 0.985}
edges:
- [0, 1]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [4, 5]
- [4, 6]
- [5, 6]
