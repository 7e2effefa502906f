id: syn-4019
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1020
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1020
nodes:
- {id: 0, label: LEG_B, length: 0.27196374283384417, volume: 0.25256154357950766,
  height: 0.2796016957507641}
- {id: 1, label: BODY, length: 0.0853916371654052, volume: 0.18562874251497005, height: 0.7105165366034931}
- {id: 2, label: LEG_A, length: 0.2293291240955159, volume: 0.2670658682634731, height: 0.3740510697032436}
- {id: 3, label: ARM_B, length: 0.14774807831866593, volume: 0.08942115768463074,
  height: 0.8502415458937199}
- {id: 4, label: HEAD, length: 0.08409862964947078, volume: 0.11177644710578843, height: 0.9119286510590859}
- {id: 5, label: ARM_A, length: 0.181468787937098, volume: 0.09354624085163007, height: 0.6915113871635612}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
