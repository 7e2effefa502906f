id: syn-2095
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17588747588302964, volume: 0.11169811320754719,
  height: 0.8045843045843046}
- {id: 1, label: LEG_B, length: 0.2467543602821887, volume: 0.24279245283018874, height: 0.40364265364265367}
- {id: 2, label: BODY, length: 0.07530024013870021, volume: 0.17207547169811324, height: 0.666951566951567}
- {id: 3, label: HEAD, length: 0.09062922582737706, volume: 0.12603773584905661, height: 0.8903133903133903}
- {id: 4, label: ARM_A, length: 0.17588747588302964, volume: 0.1107169811320755, height: 0.8041958041958043}
- {id: 5, label: LEG_A, length: 0.23554122198567493, volume: 0.2366792452830189, height: 0.2701400254591743}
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
