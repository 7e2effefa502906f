id: syn-3807
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1740
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1740
nodes:
- {id: 0, label: ARM_A, length: 0.13891080829568228, volume: 0.11342035230008872,
  height: 0.7323214285714287}
- {id: 1, label: LEG_A, length: 0.2728006431665225, volume: 0.2572551007476873, height: 0.2796052631578947}
- {id: 2, label: HEAD, length: 0.11700715315729525, volume: 0.15029780762894437, height: 0.8800000000000001}
- {id: 3, label: BODY, length: 0.06808812665357841, volume: 0.14079330883284757, height: 0.678968253968254}
- {id: 4, label: LEG_B, length: 0.2587420052720118, volume: 0.2402737295653276, height: 0.28861003861003864}
- {id: 5, label: ARM_B, length: 0.14445126345490975, volume: 0.09795970092510456,
  height: 0.7085034013605445}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
