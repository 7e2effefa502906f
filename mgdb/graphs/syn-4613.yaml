id: syn-4613
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2805
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2805
nodes:
- {id: 0, label: LEG_A, length: 0.24040320240111324, volume: 0.21137527175818785,
  height: 0.3183734530123759}
- {id: 1, label: LEG_B, length: 0.2330271157707461, volume: 0.21228697664632867, height: 0.3347596633861075}
- {id: 2, label: BODY, length: 0.07823081292270298, volume: 0.19608668209551863, height: 0.7764282501124606}
- {id: 3, label: ARM_B, length: 0.15850681574992642, volume: 0.08492881688757979,
  height: 0.6854636591478697}
- {id: 4, label: ARM_A, length: 0.17381397374480823, volume: 0.11908268462023987,
  height: 0.735632183908046}
- {id: 5, label: HEAD_UPARM, length: 0.11601807941070313, volume: 0.17623956799214532,
  height: 0.9377192982456141}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
