id: syn-4515
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 915
nodes:
- {id: 0, label: BODY_LEGS, length: 0.19535173076802975, volume: 0.42798284705288825,
  height: 0.6783234126984128}
- {id: 1, label: BODY_LEGS, length: 0.2933173532539276, volume: 0.18893466745144202,
  height: 0.1944444444444444}
- {id: 2, label: ARM_A, length: 0.17046058315541207, volume: 0.13083326326410494,
  height: 0.7413888888888889}
- {id: 3, label: BODY, length: 0.027227755484048235, volume: 0.02892457748255276,
  height: 0.8944444444444443}
- {id: 4, label: HEAD, length: 0.0919635049229861, volume: 0.12410661733792988, height: 0.9285714285714285}
- {id: 5, label: ARM_A, length: 0.024924729495574782, volume: 0.023963676111998653,
  height: 0.8645833333333333}
- {id: 6, label: LOWBODY, length: 0.053956549798253504, volume: 0.0279155805936265,
  height: 0.7395833333333335}
- {id: 7, label: ARM_B, length: 0.142797793121768, volume: 0.047338770705456994, height: 0.6354166666666666}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
