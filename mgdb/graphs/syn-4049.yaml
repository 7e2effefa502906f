id: syn-4049
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1920
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1920
nodes:
- {id: 0, label: ARM_B, length: 0.16968893445147187, volume: 0.10939727802981207,
  height: 0.8342602892102334}
- {id: 1, label: HEAD, length: 0.09295831700735269, volume: 0.13622812702527543, height: 0.8356854838709676}
- {id: 2, label: LEG_B, length: 0.2299189323732144, volume: 0.24381075826312382, height: 0.30645161290322576}
- {id: 3, label: LOWBODY, length: 0.060831462908041284, volume: 0.14620868438107584,
  height: 0.6387096774193549}
- {id: 4, label: BODY, length: 0.04238016601089077, volume: 0.047310434219053794,
  height: 0.7598566308243726}
- {id: 5, label: LEG_A, length: 0.2546484302362422, volume: 0.2454957874270901, height: 0.3021243115656962}
- {id: 6, label: LOWBODY, length: 0.029653744777641638, volume: 0.022553467271548933,
  height: 0.753763440860215}
- {id: 7, label: ARM_A, length: 0.11992001223514524, volume: 0.0489954633830201, height: 0.8596491228070176}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
