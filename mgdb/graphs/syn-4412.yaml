id: syn-4412
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2250
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2250
nodes:
- {id: 0, label: LEG_A, length: 0.23327983810953593, volume: 0.23339011925042588,
  height: 0.28059259259259245}
- {id: 1, label: LOWBODY, length: 0.07668324059327707, volume: 0.16996461800550386,
  height: 0.6615238095238095}
- {id: 2, label: LEG_B, length: 0.24995336937514873, volume: 0.24059756257371248,
  height: 0.2872727272727272}
- {id: 3, label: ARM_A, length: 0.15605128843137137, volume: 0.0934346743546062, height: 0.8546172839506174}
- {id: 4, label: BODY, length: 0.07175991090758449, volume: 0.03957541606604639, height: 0.7362222222222222}
- {id: 5, label: HEAD, length: 0.08853198245107476, volume: 0.14493513301009042, height: 0.8922352941176469}
- {id: 6, label: ARM_B, length: 0.1237403701320077, volume: 0.07810247673961472, height: 0.8021818181818182}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
