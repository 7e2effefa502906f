id: syn-1478
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.17552010511481325, volume: 0.09790382244143031,
  height: 0.7250000000000001}
- {id: 1, label: BODY_LEGS, length: 0.512851490317781, volume: 0.6413070283600492,
  height: 0.3575605680868838}
- {id: 2, label: HEAD_UPARM, length: 0.1361082994525925, volume: 0.16572133168927247,
  height: 0.8939628482972135}
- {id: 3, label: ARM_A, length: 0.17552010511481328, volume: 0.09506781750924782,
  height: 0.7250000000000001}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
