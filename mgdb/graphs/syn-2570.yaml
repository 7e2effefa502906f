id: syn-2570
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1461245692099515, volume: 0.08041349292709467, height: 0.8320105820105821}
- {id: 1, label: BODY, length: 0.01827788516066115, volume: 0.0249183895538629, height: 0.8209876543209876}
- {id: 2, label: HEAD, length: 0.0737991855248514, volume: 0.11501632208922744, height: 0.9197530864197532}
- {id: 3, label: LOWBODY, length: 0.0948111026616003, volume: 0.22263329706202398,
  height: 0.6975308641975307}
- {id: 4, label: LEG_B, length: 0.2593998767931818, volume: 0.21675734494015236, height: 0.2962962962962963}
- {id: 5, label: ARM_A, length: 0.1631285982630533, volume: 0.08813928182807401, height: 0.8064516129032259}
- {id: 6, label: LEG_A, length: 0.2444587823867005, volume: 0.2521218715995648, height: 0.3121693121693122}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
