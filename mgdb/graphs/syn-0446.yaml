id: syn-0446
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.018746156548430287, volume: 0.0005518763796909492,
  height: 0.5157004830917875}
- {id: 1, label: UNLABELED, length: 0.02515850919256855, volume: 0.0015452538631346576,
  height: 0.5082125603864734}
- {id: 2, label: ARM_B, length: 0.1674040434188957, volume: 0.08587196467991169, height: 0.7135265700483092}
- {id: 3, label: HEAD, length: 0.08292076072804679, volume: 0.12262693156732891, height: 0.9042443064182195}
- {id: 4, label: LEG_B, length: 0.2498090675657954, volume: 0.2519867549668874, height: 0.27512666431012134}
- {id: 5, label: BODY, length: 0.09236526440532279, volume: 0.2131346578366446, height: 0.6601751207729468}
- {id: 6, label: ARM_A, length: 0.14969982636879675, volume: 0.108719646799117, height: 0.7129804662885948}
- {id: 7, label: LEG_A, length: 0.21389637177214366, volume: 0.21556291390728474,
  height: 0.28646037341689506}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
