id: syn-0122
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.18643367000556774, volume: 0.12799848298094244,
  height: 0.9013402829486225}
- {id: 1, label: LEG_B, length: 0.24191295189218023, volume: 0.24936000758509527,
  height: 0.26107594936708856}
- {id: 2, label: BODY, length: 0.07014872098984264, volume: 0.18090452261306533, height: 0.6526898734177214}
- {id: 3, label: HEAD, length: 0.07355421894838404, volume: 0.08191902910780316, height: 0.8662974683544303}
- {id: 4, label: LEG_A, length: 0.2415167681584576, volume: 0.23987863847539584, height: 0.26107594936708856}
- {id: 5, label: ARM_A, length: 0.18643367000556774, volume: 0.11993931923769792,
  height: 0.9013402829486225}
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
