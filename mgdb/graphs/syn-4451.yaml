id: syn-4451
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 150
nodes:
- {id: 0, label: LEG_B, length: 0.16309454215762517, volume: 0.10387121502491374,
  height: 0.17968749999999997}
- {id: 1, label: ARM_B, length: 0.2001560365103347, volume: 0.11754184234061579, height: 0.6217013888888888}
- {id: 2, label: BODY_LEGS, length: 0.1756302291941171, volume: 0.4273668072058259,
  height: 0.5394965277777778}
- {id: 3, label: HEAD, length: 0.09415954595628695, volume: 0.11089817299092883, height: 0.9058493589743589}
- {id: 4, label: LEG_A, length: 0.1506536059999674, volume: 0.11639197649163151, height: 0.20312499999999997}
- {id: 5, label: BODY, length: 0.0379328078787755, volume: 0.04292832502874664, height: 0.7666666666666665}
- {id: 6, label: ARM_A, length: 0.17837323230289312, volume: 0.08100166091733742,
  height: 0.6520061728395061}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [5, 6]
