id: syn-3839
topology: ARM+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2670
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2670
nodes:
- {id: 0, label: LEG_B, length: 0.23167431644252345, volume: 0.1107864312031508, height: 0.20370370370370378}
- {id: 1, label: BODY_LEGS, length: 0.2367054440961629, volume: 0.49510862660398935,
  height: 0.5987654320987653}
- {id: 2, label: LEG_A, length: 0.23569435236364936, volume: 0.10062253843221955,
  height: 0.1975308641975309}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.12431822107937428, volume: 0.20797865582518105,
  height: 0.9012345679012346}
- {id: 4, label: ARM_A, length: 0.17160766601829008, volume: 0.08550374793545928,
  height: 0.6840628507295174}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
