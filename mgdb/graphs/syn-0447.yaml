id: syn-0447
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23951939055553345, volume: 0.2290142997489357, height: 0.2339265672599006}
- {id: 1, label: ARM_B, length: 0.18246413525121094, volume: 0.09605938216351925,
  height: 0.7261375661375661}
- {id: 2, label: LOWBODY, length: 0.0681054825898436, volume: 0.13437397664010478,
  height: 0.5784832451499118}
- {id: 3, label: BODY, length: 0.03940839664689685, volume: 0.06091038096277698, height: 0.7157974300831443}
- {id: 4, label: LEG_A, length: 0.25749003179788194, volume: 0.24069424735290904,
  height: 0.25411125411125407}
- {id: 5, label: HEAD_UPARM, length: 0.08698165182576655, volume: 0.14474402357821195,
  height: 0.8885361552028217}
- {id: 6, label: ARM_A, length: 0.1260309113328666, volume: 0.09420368955354218, height: 0.6257309941520468}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
