id: syn-0402
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18034001441682287, volume: 0.10718281494741555,
  height: 0.8372093023255813}
- {id: 1, label: LEG_B, length: 0.24606474213378415, volume: 0.24580443052136947,
  height: 0.23428995546759018}
- {id: 2, label: BODY, length: 0.07230926115203601, volume: 0.1867308122622511, height: 0.5763081395348837}
- {id: 3, label: HEAD, length: 0.07757483915036939, volume: 0.11971358245692551, height: 0.7725290697674418}
- {id: 4, label: LEG_A, length: 0.24957512746600644, volume: 0.23517565450883868,
  height: 0.23404255319148926}
- {id: 5, label: ARM_A, length: 0.17413601568098108, volume: 0.10539270530319984,
  height: 0.8372093023255813}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
