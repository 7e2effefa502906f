id: syn-1998
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+t_pose+kick_r+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: t_pose
  left_arm_pose: kick_r
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.1582261294732544, volume: 0.09866845483283838, height: 0.8207792207792205}
- {id: 1, label: LEG_B, length: 0.24959023472689096, volume: 0.25203563559727943,
  height: 0.26785714285714285}
- {id: 2, label: BODY, length: 0.07588851538905024, volume: 0.18124341412012643, height: 0.6696428571428571}
- {id: 3, label: HEAD, length: 0.08454852513745081, volume: 0.11964747581185936, height: 0.8953399541634834}
- {id: 4, label: LEG_A, length: 0.252695051719386, volume: 0.24389309320816172, height: 0.26785714285714285}
- {id: 5, label: ARM_A, length: 0.17905154355396755, volume: 0.10451192642973464,
  height: 0.8009931245225362}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
