id: syn-0652
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+legs_together+a_pose+head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: legs_together
  left_arm_pose: a_pose
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.21466662292061045, volume: 0.09113924050632913,
  height: 0.7932159165035877}
- {id: 1, label: BODY_LEGS, length: 0.4159526072826159, volume: 0.6941111722619703,
  height: 0.3773972602739726}
- {id: 2, label: UNLABELED, length: 0.021137007411265615, volume: 0.008475509080902588,
  height: 0.7960426179604261}
- {id: 3, label: HEAD, length: 0.09792187222698567, volume: 0.10742982938910292, height: 0.9103065883887802}
- {id: 4, label: ARM_A, length: 0.25032189015852235, volume: 0.0988442487616951, height: 0.732876712328767}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
