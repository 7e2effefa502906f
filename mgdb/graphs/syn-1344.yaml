id: syn-1344
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19211849038143947, volume: 0.09337748344370861,
  height: 0.6465306122448979}
- {id: 1, label: HEAD, length: 0.0713414986004637, volume: 0.1, height: 0.9142857142857143}
- {id: 2, label: BODY, length: 0.08400062669918365, volume: 0.20675496688741724, height: 0.6928571428571428}
- {id: 3, label: UNLABELED, length: 0.010525413098311042, volume: 0.0060927152317880795,
  height: 0.8142857142857143}
- {id: 4, label: ARM_A, length: 0.16214544838771305, volume: 0.08701986754966888,
  height: 0.9469387755102041}
- {id: 5, label: LEG_B, length: 0.22649576810417674, volume: 0.24635761589403973,
  height: 0.384942084942085}
- {id: 6, label: LEG_A, length: 0.2533727547287123, volume: 0.26039735099337746, height: 0.268452380952381}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
