id: syn-4263
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_B, length: 0.1663414675924558, volume: 0.10708577517314864, height: 0.7100308641975308}
- {id: 1, label: LEG_B, length: 0.24802782874971843, volume: 0.23335109216835379,
  height: 0.2667695473251028}
- {id: 2, label: LOWBODY, length: 0.09218374849674871, volume: 0.19232818327117743,
  height: 0.6805555555555556}
- {id: 3, label: BODY, length: 0.018340730868427496, volume: 0.016782099094299417,
  height: 0.8055555555555556}
- {id: 4, label: HEAD, length: 0.07224173879019308, volume: 0.1267980820458178, height: 0.9159544159544158}
- {id: 5, label: LEG_A, length: 0.2488193345805886, volume: 0.22615876398508258, height: 0.2835648148148148}
- {id: 6, label: ARM_A, length: 0.15404515092186802, volume: 0.0974960042621204, height: 0.6865354938271605}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
