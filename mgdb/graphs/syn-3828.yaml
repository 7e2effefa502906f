id: syn-3828
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2400
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2400
nodes:
- {id: 0, label: ARM_B, length: 0.14921784316140219, volume: 0.10215124719545995,
  height: 0.7117918313570488}
- {id: 1, label: LEG_B, length: 0.2639934911974633, volume: 0.2497030487000132, height: 0.2837465564738291}
- {id: 2, label: HEAD, length: 0.1021754491460377, volume: 0.14016101359377062, height: 0.8924242424242423}
- {id: 3, label: BODY, length: 0.0682896215786561, volume: 0.15111521710439488, height: 0.6765151515151513}
- {id: 4, label: LEG_A, length: 0.2715749141431812, volume: 0.24732743830011877, height: 0.2823691460055096}
- {id: 5, label: ARM_A, length: 0.14474868077325936, volume: 0.10954203510624258,
  height: 0.7345041322314049}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
