id: syn-0876
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.14733878793611999, volume: 0.11104321257092972,
  height: 0.7420634920634922}
- {id: 1, label: LEG_B, length: 0.2546482124037902, volume: 0.2112614578786556, height: 0.28319783197831977}
- {id: 2, label: LOWBODY, length: 0.10020778280334747, volume: 0.2306416412047141,
  height: 0.6597222222222222}
- {id: 3, label: BODY, length: 0.02148825173578602, volume: 0.016324749017896115,
  height: 0.798611111111111}
- {id: 4, label: HEAD, length: 0.07641350787737276, volume: 0.11252728066346573, height: 0.9097222222222221}
- {id: 5, label: LEG_A, length: 0.229829902562555, volume: 0.2327367961588826, height: 0.27083333333333337}
- {id: 6, label: ARM_A, length: 0.17007355468102878, volume: 0.08546486250545614,
  height: 0.7355967078189299}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
