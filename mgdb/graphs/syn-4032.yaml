id: syn-4032
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1410
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1410
nodes:
- {id: 0, label: ARM_B, length: 0.17456115464468053, volume: 0.09942047649710238,
  height: 0.8319458896982309}
- {id: 1, label: HEAD, length: 0.09054869870452058, volume: 0.12041210560206053, height: 0.8440860215053765}
- {id: 2, label: LEG_B, length: 0.2371674171031304, volume: 0.2553766902768835, height: 0.2951987996999249}
- {id: 3, label: ARM_A, length: 0.16403575256436195, volume: 0.0952994204764971, height: 0.6917562724014336}
- {id: 4, label: BODY, length: 0.06572943187694863, volume: 0.16033483580167418, height: 0.6304985337243402}
- {id: 5, label: LEG_A, length: 0.267957545106358, volume: 0.26915647134578236, height: 0.2875772134522991}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
