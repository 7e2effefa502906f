id: syn-2969
topology: ARM*2+BODY+BODY_UPARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.26405792620568447, volume: 0.25586820236186036,
  height: 0.3127572016460906}
- {id: 1, label: BODY, length: 0.033436514490251104, volume: 0.06998104679982506,
  height: 0.6604938271604938}
- {id: 2, label: LEG_A, length: 0.2681624473667734, volume: 0.22627205131943434, height: 0.30270655270655267}
- {id: 3, label: BODY_UPARM, length: 0.06467342271964181, volume: 0.1461583321183846,
  height: 0.7777777777777777}
- {id: 4, label: ARM_B, length: 0.1629572254683669, volume: 0.09651552704475873, height: 0.7798353909465021}
- {id: 5, label: ARM_A, length: 0.13073834790738798, volume: 0.08419594693103952,
  height: 0.6373456790123457}
- {id: 6, label: HEAD, length: 0.07597411584189427, volume: 0.12100889342469749, height: 0.9312169312169312}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
