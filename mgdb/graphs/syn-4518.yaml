id: syn-4518
topology: FULL+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 15
nodes:
- {id: 0, label: LEG_B, length: 0.32450087437965697, volume: 0.16121874199880512,
  height: 0.2193200663349917}
- {id: 1, label: FULL, length: 0.34672775316589655, volume: 0.6647606042502346, height: 0.7388059701492538}
- {id: 2, label: LEG_A, length: 0.3287713724544464, volume: 0.17402065375096012, height: 0.2623976889744824}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
