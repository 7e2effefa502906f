id: syn-4392
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1380
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1380
nodes:
- {id: 0, label: BODY_LEGS, length: 0.13478501165785686, volume: 0.36770779556014455,
  height: 0.6394027913015254}
- {id: 1, label: HEAD, length: 0.07264697920048163, volume: 0.10493030459473413, height: 0.9105485232067511}
- {id: 2, label: LEG_A, length: 0.2040118581158639, volume: 0.1659783169850284, height: 0.24096248146881058}
- {id: 3, label: ARM_A, length: 0.18952244653431485, volume: 0.10144553433144037,
  height: 0.8461833525124663}
- {id: 4, label: ARM_B, length: 0.1811103272943295, volume: 0.10144553433144037, height: 0.8374208860759494}
- {id: 5, label: LEG_B, length: 0.21792337719715335, volume: 0.15849251419721216,
  height: 0.22289029535864976}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 5]
- [3, 4]
