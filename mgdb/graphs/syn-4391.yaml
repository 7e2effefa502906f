id: syn-4391
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1350
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1350
nodes:
- {id: 0, label: ARM_A, length: 0.16706820974879774, volume: 0.09824699110413397,
  height: 0.7539355322338829}
- {id: 1, label: HEAD, length: 0.07141305995301353, volume: 0.11525379382522241, height: 0.7605072463768116}
- {id: 2, label: ARM_B, length: 0.17739065896170664, volume: 0.09379905808477237,
  height: 0.8317028985507245}
- {id: 3, label: BODY, length: 0.12968407547931005, volume: 0.34968602825745687, height: 0.5382525083612041}
- {id: 4, label: LEG_A, length: 0.21241117642662147, volume: 0.17137624280481425,
  height: 0.19620958751393525}
- {id: 5, label: LEG_B, length: 0.21567258008847706, volume: 0.17006802721088435,
  height: 0.1915760869565217}
- {id: 6, label: UNLABELED, length: 0.02636023934207357, volume: 0.0015698587127158557,
  height: 0.9891304347826088}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
