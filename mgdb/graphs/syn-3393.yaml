id: syn-3393
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: full~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 0
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.03836313923157122, volume: 0.001030868793310807,
  height: 0.6234567901234569}
- {id: 1, label: UNLABELED, length: 0.02583935026136991, volume: 0.001030868793310807,
  height: 0.6219135802469136}
- {id: 2, label: ARM_A, length: 0.16925980696171963, volume: 0.0893419620869366, height: 0.773589065255732}
- {id: 3, label: HEAD_UPARM, length: 0.09410061540008151, volume: 0.17358685069583643,
  height: 0.9012345679012346}
- {id: 4, label: BODY, length: 0.0934218055720474, volume: 0.1715251131092148, height: 0.7093621399176955}
- {id: 5, label: LEG_B, length: 0.1790615663108865, volume: 0.09770345341045758, height: 0.15173237753882915}
- {id: 6, label: BODY_LEGS, length: 0.12325892165846757, volume: 0.2820571559475402,
  height: 0.4693147253533727}
- {id: 7, label: LEG_A, length: 0.1660244778292096, volume: 0.08676479010365958, height: 0.14660493827160498}
- {id: 8, label: LOWARM_A, length: 0.11067031677464678, volume: 0.09695893705973312,
  height: 0.5772146415421269}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
