id: syn-2401
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+legs_together+walk_r+head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: legs_together
  left_arm_pose: walk_r
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.2568547979494003, volume: 0.09582328106151991, height: 0.7705627705627704}
- {id: 1, label: BODY_LEGS, length: 0.41408812163710124, volume: 0.6463359469240048,
  height: 0.35271078128220984}
- {id: 2, label: UNLABELED, length: 0.01901081159983267, volume: 0.008670084439083233,
  height: 0.7662337662337662}
- {id: 3, label: HEAD, length: 0.12466289638692371, volume: 0.1338208685162847, height: 0.8896103896103896}
- {id: 4, label: ARM_A, length: 0.18538337242674224, volume: 0.11534981905910736,
  height: 0.7066115702479339}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
