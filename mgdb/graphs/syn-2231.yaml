id: syn-2231
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17043429764996537, volume: 0.09680749096807491,
  height: 0.6843501326259945}
- {id: 1, label: BODY, length: 0.08050273869148854, volume: 0.1714959817149598, height: 0.666096866096866}
- {id: 2, label: UNLABELED, length: 0.012518095471821547, volume: 0.008700140087001401,
  height: 0.7692307692307692}
- {id: 3, label: HEAD, length: 0.09271809552466362, volume: 0.1421514414215144, height: 0.8910256410256411}
- {id: 4, label: LEG_B, length: 0.2531559858172599, volume: 0.23999115239991153, height: 0.40364265364265367}
- {id: 5, label: ARM_A, length: 0.14851097062331095, volume: 0.1108161911081619, height: 0.685128205128205}
- {id: 6, label: LEG_A, length: 0.2421598162214902, volume: 0.230037602300376, height: 0.2701400254591743}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
