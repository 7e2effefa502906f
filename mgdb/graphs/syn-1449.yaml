id: syn-1449
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2521330029489027, volume: 0.08624496687881542, height: 0.879751461988304}
- {id: 1, label: BODY_LEGS, length: 0.3902121477424033, volume: 0.7225613716067021,
  height: 0.36410361842105265}
- {id: 2, label: HEAD, length: 0.09750656589001735, volume: 0.10572801662553578, height: 0.9004934210526315}
- {id: 3, label: ARM_A, length: 0.2601482834186767, volume: 0.0854656448889466, height: 0.8804824561403506}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
