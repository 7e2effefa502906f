id: syn-3307
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18385505265890076, volume: 0.11497712496990128,
  height: 0.5834015834015835}
- {id: 1, label: BODY, length: 0.07695793909554605, volume: 0.17397062364555746, height: 0.5555555555555555}
- {id: 2, label: UNLABELED, length: 0.013204695843512195, volume: 0.0069227064772453654,
  height: 0.6487093153759821}
- {id: 3, label: HEAD, length: 0.08117907499244591, volume: 0.12244160847580063, height: 0.7472766884531591}
- {id: 4, label: LEG_B, length: 0.23131396919014807, volume: 0.24385986034192153,
  height: 0.2243186582809224}
- {id: 5, label: ARM_A, length: 0.17980988282090363, volume: 0.09932578858656393,
  height: 0.8377104377104377}
- {id: 6, label: LEG_A, length: 0.23367938539854327, volume: 0.23850228750300986,
  height: 0.2243186582809224}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
