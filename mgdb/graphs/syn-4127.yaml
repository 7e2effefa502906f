id: syn-4127
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_A, length: 0.18835580172455504, volume: 0.09322033898305085,
  height: 0.8775275735294118}
- {id: 1, label: HEAD, length: 0.07915517724249607, volume: 0.11358665937670859, height: 0.9213800904977376}
- {id: 2, label: LEG_A, length: 0.22456142451788483, volume: 0.25779114270092945,
  height: 0.327328431372549}
- {id: 3, label: BODY, length: 0.08593892996343931, volume: 0.21036085292509568, height: 0.6919934640522877}
- {id: 4, label: LEG_B, length: 0.2296110599970195, volume: 0.2240295243302351, height: 0.2735760971055089}
- {id: 5, label: ARM_B, length: 0.19237760655460517, volume: 0.1010114816839803, height: 0.7986591695501731}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
