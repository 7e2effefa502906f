id: syn-4020
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 870
nodes:
- {id: 0, label: LEG_A, length: 0.12266418766284007, volume: 0.047351627313337585,
  height: 0.03545454545454548}
- {id: 1, label: LEG_B, length: 0.0898006685110136, volume: 0.045820038289725584,
  height: 0.22727272727272727}
- {id: 2, label: UNLABELED, length: 0.037310253471947136, volume: 0.007147415443522654,
  height: 0.10606060606060608}
- {id: 3, label: LEG_A, length: 0.09361750073306362, volume: 0.04773452456924058,
  height: 0.21818181818181823}
- {id: 4, label: BODY_LEGS, length: 0.22082276662510142, volume: 0.5412890874282068,
  height: 0.6631578947368422}
- {id: 5, label: ARM_B, length: 0.17368466095195176, volume: 0.09521378430121251,
  height: 0.7493506493506493}
- {id: 6, label: BODY, length: 0.01985157602264132, volume: 0.02131461391193363, height: 0.9191919191919192}
- {id: 7, label: ARM_A, length: 0.15705381305052651, volume: 0.08691767708998084,
  height: 0.7505050505050506}
- {id: 8, label: HEAD, length: 0.08519457297091458, volume: 0.10721123165283981, height: 0.9502164502164504}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
