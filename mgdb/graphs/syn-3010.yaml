id: syn-3010
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 2
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.22263221843152098, volume: 0.202212522576761, height: 0.2499120956399438}
- {id: 1, label: ARM_B, length: 0.1638266512049741, volume: 0.17000301023479833, height: 0.7287051687763714}
- {id: 2, label: LOWARM_A, length: 0.015846374398487042, volume: 0.016255267910897053,
  height: 0.5534458509142054}
- {id: 3, label: BODY, length: 0.08151276302975101, volume: 0.1446417820590006, height: 0.6645569620253166}
- {id: 4, label: HEAD, length: 0.08690711951660723, volume: 0.11950632149307647, height: 0.8976172747580046}
- {id: 5, label: LEG_A, length: 0.22876629565757098, volume: 0.2046207104154124, height: 0.25000000000000006}
- {id: 6, label: ARM_A, length: 0.20050857776108863, volume: 0.1427603853100542, height: 0.7148567621585611}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
