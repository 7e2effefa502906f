id: syn-4183
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_A, length: 0.1755737317586469, volume: 0.10182733050847458, height: 0.717892156862745}
- {id: 1, label: HEAD, length: 0.09529958823410807, volume: 0.12010063559322033, height: 0.8499999999999999}
- {id: 2, label: BODY, length: 0.02040133380037294, volume: 0.02145127118644068, height: 0.7302083333333332}
- {id: 3, label: ARM_B, length: 0.19441819649325773, volume: 0.09864936440677965,
  height: 0.879642857142857}
- {id: 4, label: LOWBODY, length: 0.07036928717550224, volume: 0.170948093220339,
  height: 0.6382575757575759}
- {id: 5, label: LEG_A, length: 0.23009365745083613, volume: 0.2537076271186441, height: 0.2875}
- {id: 6, label: LEG_B, length: 0.21384420508727595, volume: 0.2333156779661017, height: 0.7607142857142857}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
