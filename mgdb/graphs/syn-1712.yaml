id: syn-1712
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23869600187483853, volume: 0.23834644158833687,
  height: 0.23770818391903728}
- {id: 1, label: ARM_B, length: 0.17405136468190247, volume: 0.09783234222136966,
  height: 0.8366773675762439}
- {id: 2, label: BODY, length: 0.07820662452286554, volume: 0.19537694225973531, height: 0.5845193508114856}
- {id: 3, label: HEAD, length: 0.08811760712911867, volume: 0.12977172453481683, height: 0.774619960343688}
- {id: 4, label: LEG_A, length: 0.24472437305225328, volume: 0.23834644158833687,
  height: 0.2487050761016813}
- {id: 5, label: ARM_A, length: 0.17620402873902144, volume: 0.1003261078074046, height: 0.8370786516853932}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
