id: syn-4626
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 645
nodes:
- {id: 0, label: LEG_A, length: 0.2524508839422197, volume: 0.2206152264885104, height: 0.33582089552238803}
- {id: 1, label: BODY_LEGS, length: 0.08222277194299675, volume: 0.22105572278099997,
  height: 0.7534443168771526}
- {id: 2, label: LEG_B, length: 0.17696433222208136, volume: 0.20703325747008297,
  height: 0.44029850746268645}
- {id: 3, label: ARM_B, length: 0.17596781166262243, volume: 0.10586594229498568,
  height: 0.7344527363184079}
- {id: 4, label: ARM_A, length: 0.2041976375129779, volume: 0.10513178180750314, height: 0.7432157394843959}
- {id: 5, label: HEAD, length: 0.10819656271710178, volume: 0.14029806915791793, height: 0.9114842454394693}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
