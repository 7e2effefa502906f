id: syn-4634
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2085
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2085
nodes:
- {id: 0, label: LOWBODY, length: 0.057296499248686586, volume: 0.14972379654207618,
  height: 0.4595034595034595}
- {id: 1, label: ARM_B, length: 0.18509596587071267, volume: 0.09620489274696893,
  height: 0.7330827067669172}
- {id: 2, label: LEG_B, length: 0.2324712024136397, volume: 0.26967501255470266, height: 0.1826547043938348}
- {id: 3, label: BODY, length: 0.018484967776205036, volume: 0.025898558002726165,
  height: 0.5793650793650793}
- {id: 4, label: HEAD, length: 0.07716197342107688, volume: 0.11693808738073033, height: 0.7301587301587301}
- {id: 5, label: LEG_A, length: 0.2276666748029588, volume: 0.25202668771073966, height: 0.21837421837421833}
- {id: 6, label: ARM_A, length: 0.16274934589295414, volume: 0.08881555348303322,
  height: 0.7621527777777777}
- {id: 7, label: UNLABELED, length: 0.019536685286883106, volume: 0.0005021881053160198,
  height: 0.9841269841269843}
- {id: 8, label: UNLABELED, length: 0.019536685286883106, volume: 0.00021522347370686563,
  height: 0.9682539682539684}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
