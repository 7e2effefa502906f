id: syn-3839
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_A, length: 0.2098665162930573, volume: 0.09008776458440888, height: 0.7000000000000001}
- {id: 1, label: BODY_ARM, length: 0.10384637280859127, volume: 0.23335054207537428,
  height: 0.7035993740219092}
- {id: 2, label: HEAD_UPARM, length: 0.1129414012798612, volume: 0.18301497160557562,
  height: 0.9066901408450705}
- {id: 3, label: LEG_A, length: 0.2906778767943376, volume: 0.24393391843056272, height: 0.2707022275496952}
- {id: 4, label: LEG_B, length: 0.2826678328241526, volume: 0.24961280330407848, height: 0.29172001707212974}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
