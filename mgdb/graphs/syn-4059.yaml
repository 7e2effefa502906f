id: syn-4059
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2040
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2040
nodes:
- {id: 0, label: ARM_B, length: 0.1690951849171259, volume: 0.09044054485212909, height: 0.8301075268817203}
- {id: 1, label: BODY_LEGS, length: 0.1507027091014215, volume: 0.38740949809792613,
  height: 0.5305299539170506}
- {id: 2, label: BODY, length: 0.023134863933709022, volume: 0.01693459320161983,
  height: 0.7661290322580645}
- {id: 3, label: LEG_B, length: 0.20830155192648797, volume: 0.14738004663148851,
  height: 0.19259962049335863}
- {id: 4, label: HEAD, length: 0.06418902666579945, volume: 0.09804884034850901, height: 0.8592375366568913}
- {id: 5, label: LEG_A, length: 0.22080094331264885, volume: 0.16480549760706834,
  height: 0.2334229390681004}
- {id: 6, label: ARM_A, length: 0.16377572014280722, volume: 0.09498097926125905,
  height: 0.8405017921146954}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
