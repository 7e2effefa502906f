id: syn-4475
topology: FULL+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2715
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2715
nodes:
- {id: 0, label: LEG_B, length: 0.35221880159110003, volume: 0.21121463372937857,
  height: 0.24513888888888888}
- {id: 1, label: FULL, length: 0.30270858153679725, volume: 0.569706812548081, height: 0.7569444444444444}
- {id: 2, label: LEG_A, length: 0.3450726168721027, volume: 0.2190785537225404, height: 0.25071225071225073}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
