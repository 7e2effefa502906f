id: syn-4345
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_B, length: 0.15166026812481376, volume: 0.08266156578767592,
  height: 0.8789743589743589}
- {id: 1, label: LEG_B, length: 0.2503478252990355, volume: 0.24265610056018583, height: 0.2696106362773028}
- {id: 2, label: BODY, length: 0.01583855167231971, volume: 0.01448285284874983, height: 0.7692307692307692}
- {id: 3, label: HEAD, length: 0.08118679491828587, volume: 0.1200983740948217, height: 0.8717948717948717}
- {id: 4, label: LOWBODY, length: 0.08850410767575227, volume: 0.1970214510178986,
  height: 0.6597222222222223}
- {id: 5, label: ARM_A, length: 0.15254157095549878, volume: 0.09277223664435033,
  height: 0.8328205128205127}
- {id: 6, label: LEG_A, length: 0.25992088135429414, volume: 0.2503074190463178, height: 0.27018043684710336}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
