id: syn-4397
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1530
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1530
nodes:
- {id: 0, label: ARM_B, length: 0.20115342691229612, volume: 0.1005284186106457, height: 0.8216679076693969}
- {id: 1, label: HEAD, length: 0.07821108189400519, volume: 0.10387936589766723, height: 0.9105485232067511}
- {id: 2, label: LEG_B, length: 0.2120276659836499, volume: 0.15427245779095244, height: 0.2107594936708861}
- {id: 3, label: BODY_LEGS, length: 0.14296226200822726, volume: 0.3880654723546849,
  height: 0.6270343580470162}
- {id: 4, label: ARM_A, length: 0.16149702096348265, volume: 0.09717747132362418,
  height: 0.7925998052580332}
- {id: 5, label: LEG_A, length: 0.20414854223833895, volume: 0.15607681402242557,
  height: 0.21713729308666008}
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
