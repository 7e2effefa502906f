id: syn-2549
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.15797511593388452, volume: 0.10154144658833673,
  height: 0.6346982758620692}
- {id: 1, label: BODY, length: 0.08019845835043002, volume: 0.18163199310121805, height: 0.59375}
- {id: 2, label: UNLABELED, length: 0.015716984409011817, volume: 0.008946857820416081,
  height: 0.6927083333333334}
- {id: 3, label: HEAD, length: 0.07088776209413544, volume: 0.104344076748949, height: 0.7760416666666669}
- {id: 4, label: ARM_A, length: 0.1657901331116069, volume: 0.09173224102619382, height: 0.8447580645161291}
- {id: 5, label: LEG_B, length: 0.25471577305046567, volume: 0.256009485825159, height: 0.2366898148148148}
- {id: 6, label: LEG_A, length: 0.25471577305046567, volume: 0.25579389888972726,
  height: 0.2366898148148148}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
