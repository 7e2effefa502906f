id: syn-2753
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+t_pose+a_pose+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: t_pose
  left_arm_pose: a_pose
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18594066595605527, volume: 0.09466071048713041,
  height: 0.8408521303258144}
- {id: 1, label: BODY, length: 0.07700550217995178, volume: 0.1820889172516486, height: 0.6851851851851852}
- {id: 2, label: LEG_B, length: 0.24139057629209903, volume: 0.2588810891299724, height: 0.27050264550264547}
- {id: 3, label: HEAD, length: 0.07516998005277074, volume: 0.11008296107211232, height: 0.90406162464986}
- {id: 4, label: ARM_A, length: 0.17910269922702407, volume: 0.10572218676877261,
  height: 0.7427849927849929}
- {id: 5, label: LEG_A, length: 0.2413905762920991, volume: 0.24856413529036378, height: 0.27050264550264547}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
