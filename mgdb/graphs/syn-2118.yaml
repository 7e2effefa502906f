id: syn-2118
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1531257385355687, volume: 0.11354118194509073, height: 0.8291176470588234}
- {id: 1, label: LEG_B, length: 0.215533362205777, volume: 0.2097099426089654, height: 0.27242647058823527}
- {id: 2, label: BODY, length: 0.09254677829782665, volume: 0.2056770590972545, height: 0.6695772058823531}
- {id: 3, label: HEAD, length: 0.13583142076931984, volume: 0.15262912982782686, height: 0.910166240409207}
- {id: 4, label: ARM_A, length: 0.1702294657370166, volume: 0.09554831704668838, height: 0.7850490196078431}
- {id: 5, label: LEG_A, length: 0.23273323445449126, volume: 0.22289436947417404,
  height: 0.25376196990424077}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
