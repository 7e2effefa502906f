id: syn-0500
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.030123432129833087, volume: 0.00167104320840296,
  height: 0.5742857142857144}
- {id: 1, label: UNLABELED, length: 0.01658325837004786, volume: 0.0019097636667462401,
  height: 0.6}
- {id: 2, label: UNLABELED, length: 0.01832734810177931, volume: 0.0009548818333731201,
  height: 0.6}
- {id: 3, label: ARM_B, length: 0.17077479442737387, volume: 0.10814036762950584,
  height: 0.7506666666666667}
- {id: 4, label: BODY_LEGS, length: 0.1658159870948476, volume: 0.4458104559560754,
  height: 0.5723104056437391}
- {id: 5, label: HEAD, length: 0.09690110081617521, volume: 0.13451897827643827, height: 0.8987301587301587}
- {id: 6, label: LEG_A, length: 0.16904938959864083, volume: 0.10957269037956553,
  height: 0.19285714285714284}
- {id: 7, label: ARM_A, length: 0.1812250023521066, volume: 0.10611124373358796, height: 0.7707482993197279}
- {id: 8, label: LEG_B, length: 0.15119968710919557, volume: 0.09131057531630461,
  height: 0.2304347826086957}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [4, 8]
- [5, 7]
- [6, 8]
