id: syn-3432
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.21351397668340416, volume: 0.10792808723843206,
  height: 0.6791164658634539}
- {id: 1, label: BODY_LEGS, length: 0.412073085690948, volume: 0.6414382552313586,
  height: 0.35719347980155924}
- {id: 2, label: HEAD, length: 0.11583213103522229, volume: 0.1389920424403183, height: 0.8915662650602408}
- {id: 3, label: BODY, length: 0.015371456419833437, volume: 0.011435307987032123,
  height: 0.7710843373493976}
- {id: 4, label: ARM_A, length: 0.24320935017059217, volume: 0.10020630710285883,
  height: 0.6814316087880935}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
