id: syn-2626
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 2
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.209275138546832, volume: 0.23193672509619498, height: 0.2784951790633609}
- {id: 1, label: LOWBODY, length: 0.08594559120983092, volume: 0.21900384779820437,
  height: 0.6302609427609428}
- {id: 2, label: LEG_A, length: 0.23223075542793103, volume: 0.2441214194100043, height: 0.25599747474747475}
- {id: 3, label: ARM_B, length: 0.17097486121721442, volume: 0.08978195810175289,
  height: 0.9046143250688706}
- {id: 4, label: UNLABELED, length: 0.010144838634807448, volume: 0.007588713125267209,
  height: 0.7386363636363636}
- {id: 5, label: UNLABELED, length: 0.010502709792720066, volume: 0.005130397605814451,
  height: 0.7613636363636364}
- {id: 6, label: HEAD, length: 0.06936918259784935, volume: 0.09566053869174862, height: 0.8522727272727273}
- {id: 7, label: ARM_A, length: 0.16636330931740503, volume: 0.08764429243266353,
  height: 0.7802033492822968}
- {id: 8, label: BODY, length: 0.045193613255409756, volume: 0.019132107738349724,
  height: 0.7765151515151515}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
