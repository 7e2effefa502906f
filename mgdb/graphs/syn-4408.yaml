id: syn-4408
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1860
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1860
nodes:
- {id: 0, label: ARM_B, length: 0.16064002445059106, volume: 0.07305047359543274,
  height: 0.8710556511761331}
- {id: 1, label: BODY, length: 0.02720252281122841, volume: 0.04022317373816012, height: 0.7650602409638555}
- {id: 2, label: BODY_LEGS, length: 0.1236782820035889, volume: 0.3508498767354353,
  height: 0.5903614457831324}
- {id: 3, label: HEAD, length: 0.06269789351917378, volume: 0.10224471259893604, height: 0.8674698795180722}
- {id: 4, label: LEG_B, length: 0.21134253947326953, volume: 0.16089269495264047,
  height: 0.20195065978198506}
- {id: 5, label: LEG_A, length: 0.21236272759302924, volume: 0.16491501232645647,
  height: 0.218412109978375}
- {id: 6, label: ARM_A, length: 0.1793840960590398, volume: 0.10717529518619437, height: 0.7804969879518073}
- {id: 7, label: UNLABELED, length: 0.022691914090079392, volume: 0.000648760866744518,
  height: 0.9869477911646586}
edges:
- [0, 1]
- [0, 3]
- [0, 7]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [2, 6]
- [4, 5]
