id: syn-0094
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.3747595851686932, volume: 0.2330147925121089, height: 0.2631857937980387}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.25591403517377237, volume: 0.5399921455687917,
  height: 0.7857142857142857}
- {id: 2, label: LEG_A, length: 0.36932637965753456, volume: 0.22699306191909935,
  height: 0.2631857937980387}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
