id: syn-0452
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_A, length: 0.2042150708883149, volume: 0.19858235823582363, height: 0.4775086505190312}
- {id: 1, label: BODY_LEGS, length: 0.25558471160049256, volume: 0.2965796579657966,
  height: 0.3145053475935829}
- {id: 2, label: LOWBODY, length: 0.07318450282397863, volume: 0.15594059405940597,
  height: 0.6919306184012067}
- {id: 3, label: BODY, length: 0.0202715563464383, volume: 0.027452745274527457, height: 0.8149509803921569}
- {id: 4, label: ARM_B, length: 0.18983637362557054, volume: 0.10351035103510353,
  height: 0.917279411764706}
- {id: 5, label: HEAD, length: 0.07393011983100556, volume: 0.11352385238523854, height: 0.9191176470588236}
- {id: 6, label: ARM_A, length: 0.18297766488419945, volume: 0.10441044104410442,
  height: 0.8096141682479443}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
