id: syn-3765
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 480
nodes:
- {id: 0, label: LOWARM_A, length: 0.07262530282634663, volume: 0.05266513644478449,
  height: 0.48311688311688317}
- {id: 1, label: LEG_B, length: 0.24067661824464662, volume: 0.17521040550879877,
  height: 0.23759398496240597}
- {id: 2, label: BODY, length: 0.032213864508833984, volume: 0.035450140270339194,
  height: 0.5285714285714286}
- {id: 3, label: BODY_ARM, length: 0.09150867473212371, volume: 0.2281305789339454,
  height: 0.6571428571428573}
- {id: 4, label: HEAD_UPARM, length: 0.10457948318190148, volume: 0.16347870441213974,
  height: 0.8785714285714287}
- {id: 5, label: LEG_A, length: 0.2820273853770593, volume: 0.2453455751083907, height: 0.2646103896103896}
- {id: 6, label: ARM_A, length: 0.1763686711290883, volume: 0.09971945932160163, height: 0.6375661375661377}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
