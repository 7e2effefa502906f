id: syn-4608
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2265
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2265
nodes:
- {id: 0, label: LEG_B, length: 0.24969744406267083, volume: 0.13364921780986766,
  height: 0.19291819291819293}
- {id: 1, label: BODY_LEGS, length: 0.19092605905628682, volume: 0.42102888086642604,
  height: 0.5892857142857143}
- {id: 2, label: HEAD_UPARM, length: 0.13017031200563514, volume: 0.21397412755716005,
  height: 0.8809523809523809}
- {id: 3, label: LEG_A, length: 0.259605238333854, volume: 0.1279332129963899, height: 0.18779761904761905}
- {id: 4, label: ARM_A, length: 0.16960094654155317, volume: 0.10341456077015644,
  height: 0.7142857142857143}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
