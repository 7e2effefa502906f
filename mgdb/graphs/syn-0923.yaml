id: syn-0923
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 2
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY, length: 0.08995835012656826, volume: 0.21467201674808095, height: 0.6367456073338427}
- {id: 1, label: LEG_B, length: 0.22688419381218206, volume: 0.2313328681088625, height: 0.266852195423624}
- {id: 2, label: LEG_A, length: 0.24312288053085768, volume: 0.23848569434752268,
  height: 0.2547225501770956}
- {id: 3, label: ARM_B, length: 0.16561600398776852, volume: 0.09970341939986042,
  height: 0.8995825602968459}
- {id: 4, label: HEAD, length: 0.07421052616457428, volume: 0.1231681786461968, height: 0.8371985157699444}
- {id: 5, label: ARM_A, length: 0.09838782677388228, volume: 0.07955338450802513,
  height: 0.7442640692640691}
- {id: 6, label: UNLABELED, length: 0.0364057541078303, volume: 0.00157013258897418,
  height: 0.8119975262832406}
- {id: 7, label: LOWARM_A, length: 0.06541446449633659, volume: 0.01151430565247732,
  height: 0.8567493112947658}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
