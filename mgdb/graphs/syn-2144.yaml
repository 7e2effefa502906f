id: syn-2144
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.14976762067925387, volume: 0.08360655737704917,
  height: 0.6256528417818741}
- {id: 1, label: LOWBODY, length: 0.09966165563935356, volume: 0.08315946348733234,
  height: 0.7025132275132278}
- {id: 2, label: BODY, length: 0.01141438338977871, volume: 0.011475409836065573,
  height: 0.7888888888888889}
- {id: 3, label: LEG_B, length: 0.19204723206657212, volume: 0.21087928464977643,
  height: 0.3753061224489797}
- {id: 4, label: LOWBODY, length: 0.07005034967329461, volume: 0.14992548435171385,
  height: 0.6852380952380952}
- {id: 5, label: LOWBODY, length: 0.01456637832722708, volume: 0.011773472429210133,
  height: 0.8071428571428572}
- {id: 6, label: HEAD, length: 0.06588803773132537, volume: 0.10760059612518628, height: 0.9142857142857144}
- {id: 7, label: ARM_A, length: 0.16406082705455324, volume: 0.09180327868852459,
  height: 0.9552995391705068}
- {id: 8, label: LEG_A, length: 0.23254351543864132, volume: 0.24977645305514154,
  height: 0.26370262390670557}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 8]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 8]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 7]
