id: syn-3815
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1950
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1950
nodes:
- {id: 0, label: ARM_A, length: 0.14862652710800484, volume: 0.11202531645569622,
  height: 0.6809327036599765}
- {id: 1, label: LEG_A, length: 0.20108515009389508, volume: 0.11430379746835444,
  height: 0.1725042634133543}
- {id: 2, label: BODY_LEGS, length: 0.21578893150173262, volume: 0.409746835443038,
  height: 0.5908414502164502}
- {id: 3, label: HEAD_UPARM, length: 0.10979929213391815, volume: 0.18848101265822786,
  height: 0.9021915584415583}
- {id: 4, label: ARM_B, length: 0.12364730577501279, volume: 0.07810126582278482,
  height: 0.7045454545454547}
- {id: 5, label: LEG_B, length: 0.20105279338743642, volume: 0.09734177215189875,
  height: 0.17789502164502163}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
