id: syn-1577
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+legs_together+walk_r+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: legs_together
  left_arm_pose: walk_r
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.23056985162967678, volume: 0.09309155918784319,
  height: 0.8325551782682509}
- {id: 1, label: BODY_LEGS, length: 0.4375356626872882, volume: 0.7024645639126548,
  height: 0.3642064144736841}
- {id: 2, label: HEAD, length: 0.10661776267211864, volume: 0.11505554846124377, height: 0.9065789473684208}
- {id: 3, label: ARM_A, length: 0.2252767230109164, volume: 0.08938832843825821, height: 0.7019980506822612}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
