id: syn-2661
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.2512718932022293, volume: 0.25296527927539353, height: 0.24496737470498403}
- {id: 1, label: ARM_B, length: 0.15879367820837814, volume: 0.10869096398533534,
  height: 0.6379310344827587}
- {id: 2, label: BODY, length: 0.07634883762854026, volume: 0.17619150312702175, height: 0.5767431972789115}
- {id: 3, label: HEAD, length: 0.07558765688234297, volume: 0.11171015742937243, height: 0.7493622448979592}
- {id: 4, label: LEG_A, length: 0.25784852552973536, volume: 0.2582488678024585, height: 0.23279696493982205}
- {id: 5, label: ARM_A, length: 0.18014940854877406, volume: 0.09219322838041837,
  height: 0.8271137026239067}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
