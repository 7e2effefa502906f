id: syn-4221
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_B, length: 0.17535513072501238, volume: 0.10014707848642866,
  height: 0.7426984126984126}
- {id: 1, label: BODY_LEGS, length: 0.2118772602258489, volume: 0.5118331327717609,
  height: 0.5495873015873015}
- {id: 2, label: HEAD, length: 0.07558428087755346, volume: 0.10816954138253777, height: 0.913015873015873}
- {id: 3, label: BODY, length: 0.019597490217740952, volume: 0.02366626554352186,
  height: 0.8014814814814814}
- {id: 4, label: ARM_A, length: 0.1938959512282834, volume: 0.08664259927797835, height: 0.7704214559386972}
- {id: 5, label: LEG_A, length: 0.16564534585262838, volume: 0.08289878325979409,
  height: 0.16666666666666666}
- {id: 6, label: LEG_B, length: 0.15804454087293232, volume: 0.08664259927797835,
  height: 0.16049382716049382}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
