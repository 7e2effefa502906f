id: syn-3220
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_r+lunge_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_r
  left_arm_pose: lunge_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.19046386557179262, volume: 0.11066491620974593,
  height: 0.8487634749524414}
- {id: 1, label: LEG_B, length: 0.21153553154555696, volume: 0.24781836435245966,
  height: 0.46865723764623707}
- {id: 2, label: BODY, length: 0.06869327198705234, volume: 0.15676886246042168, height: 0.6809738955823293}
- {id: 3, label: HEAD, length: 0.08042706496371771, volume: 0.1292763919993822, height: 0.8969210174029452}
- {id: 4, label: ARM_A, length: 0.1558673988034127, volume: 0.09336628311066492, height: 0.874854255732608}
- {id: 5, label: LEG_A, length: 0.24178930886339406, volume: 0.2583983319175226, height: 0.26786390846404484}
- {id: 6, label: UNLABELED, length: 0.018958483608054747, volume: 0.001081164568692563,
  height: 0.9156626506024097}
- {id: 7, label: UNLABELED, length: 0.032265074657018805, volume: 0.0026256853811105103,
  height: 0.9173838209982789}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
- [4, 7]
- [6, 7]
