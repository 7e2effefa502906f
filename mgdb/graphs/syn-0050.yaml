id: syn-0050
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1778888611175358, volume: 0.0927264339535599, height: 0.6957142857142857}
- {id: 1, label: BODY, length: 0.08836634111228744, volume: 0.21743810548977394, height: 0.6722689075630253}
- {id: 2, label: HEAD, length: 0.08367363256586385, volume: 0.11010302937105951, height: 0.9061224489795919}
- {id: 3, label: LEG_B, length: 0.2568519097242499, volume: 0.24942334307242806, height: 0.27954545454545454}
- {id: 4, label: ARM_A, length: 0.15604816905667016, volume: 0.10287559587882515,
  height: 0.7351190476190476}
- {id: 5, label: LEG_A, length: 0.2371710864233928, volume: 0.22743349223435336, height: 0.2777003484320557}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
