id: syn-4336
topology: ARM*2+BODY_UPARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:1110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 1110
nodes:
- {id: 0, label: ARM_A, length: 0.1764543520069126, volume: 0.08361204013377926, height: 0.7558730158730159}
- {id: 1, label: LEG_A, length: 0.2420519066239211, volume: 0.22729096989966552, height: 0.30027472527472526}
- {id: 2, label: BODY_UPARM, length: 0.10965275991771829, volume: 0.2374581939799331,
  height: 0.7135154061624649}
- {id: 3, label: HEAD, length: 0.07632030750452863, volume: 0.1320401337792642, height: 0.9206349206349208}
- {id: 4, label: LEG_B, length: 0.28525416010135335, volume: 0.2311705685618729, height: 0.2670031055900621}
- {id: 5, label: ARM_B, length: 0.11026651384556611, volume: 0.08842809364548494,
  height: 0.5979910714285714}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
