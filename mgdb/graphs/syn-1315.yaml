id: syn-1315
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16405126415481705, volume: 0.08853486550013058,
  height: 0.6912280701754385}
- {id: 1, label: UNLABELED, length: 0.026128068200877447, volume: 0.0007834943849569077,
  height: 0.5394736842105263}
- {id: 2, label: HEAD, length: 0.08040223449622497, volume: 0.10812222512405328, height: 0.9013157894736841}
- {id: 3, label: UNLABELED, length: 0.010024385937144066, volume: 0.006529119874640899,
  height: 0.793859649122807}
- {id: 4, label: LEG_B, length: 0.2388794664992282, volume: 0.24693131365891877, height: 0.26483762597984317}
- {id: 5, label: BODY, length: 0.08222723411640541, volume: 0.21062940715591538, height: 0.6776315789473685}
- {id: 6, label: ARM_A, length: 0.15008178860711824, volume: 0.09375816139984329,
  height: 0.7828947368421052}
- {id: 7, label: LEG_A, length: 0.24820555798818453, volume: 0.24471141290154086,
  height: 0.272883295194508}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
