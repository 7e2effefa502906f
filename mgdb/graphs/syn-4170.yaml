id: syn-4170
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 930
nodes:
- {id: 0, label: LEG_A, length: 0.20641587091218513, volume: 0.16007879185817467,
  height: 0.22151898734177214}
- {id: 1, label: ARM_A, length: 0.19059148232867684, volume: 0.09809586342744583,
  height: 0.8795358649789029}
- {id: 2, label: LEG_B, length: 0.1923203069024519, volume: 0.14865397242284964, height: 0.19192610331850835}
- {id: 3, label: BODY_LEGS, length: 0.14364952571592318, volume: 0.3596848325673014,
  height: 0.5761927945472248}
- {id: 4, label: HEAD, length: 0.07827266299527684, volume: 0.12593565331582401, height: 0.8286618444846293}
- {id: 5, label: ARM_B, length: 0.18875015114548616, volume: 0.10755088640840448,
  height: 0.8500000000000001}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
