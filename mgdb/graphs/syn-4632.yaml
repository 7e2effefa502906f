id: syn-4632
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1725
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1725
nodes:
- {id: 0, label: ARM_B, length: 0.16628587846510012, volume: 0.0911101598173516, height: 0.6980433632998413}
- {id: 1, label: LEG_B, length: 0.24159976526277221, volume: 0.2614868721461187, height: 0.17783321454027076}
- {id: 2, label: BODY, length: 0.0728775572167254, volume: 0.1673087899543379, height: 0.46010928961748626}
- {id: 3, label: HEAD, length: 0.08403037459066703, volume: 0.11579623287671233, height: 0.7449908925318761}
- {id: 4, label: LEG_A, length: 0.2451252470061525, volume: 0.2672659817351598, height: 0.20619307832422581}
- {id: 5, label: ARM_A, length: 0.1900811774585826, volume: 0.09703196347031964, height: 0.7801350048216007}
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
