id: syn-0645
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+legs_together+a_pose+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: legs_together
  left_arm_pose: a_pose
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.23680036275852112, volume: 0.10237963475373547,
  height: 0.8244863013698629}
- {id: 1, label: BODY_LEGS, length: 0.3991902192865726, volume: 0.6743774211400111,
  height: 0.37079173438588336}
- {id: 2, label: HEAD, length: 0.11396331438822334, volume: 0.12230215827338128, height: 0.896404109589041}
- {id: 3, label: ARM_A, length: 0.25004610356668294, volume: 0.10094078583287217,
  height: 0.732876712328767}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
