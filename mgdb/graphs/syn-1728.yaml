id: syn-1728
topology: ARM+BODY_UPARM+HEAD+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.27282988412372855, volume: 0.25368218827188727,
  height: 0.3062573443008226}
- {id: 1, label: BODY_UPARM, length: 0.0940868985266377, volume: 0.21278931479279115,
  height: 0.715818759936407}
- {id: 2, label: LEG_A, length: 0.2598680778555294, volume: 0.21169151953160736, height: 0.29744744744744744}
- {id: 3, label: ARM_A, length: 0.17589572882420176, volume: 0.10557131095050774,
  height: 0.7787787787787787}
- {id: 4, label: LOWARM_A, length: 0.10959606793401586, volume: 0.08151129814289636,
  height: 0.6283783783783784}
- {id: 5, label: HEAD, length: 0.08772334273588672, volume: 0.13475436831031015, height: 0.9121621621621621}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
