id: syn-2795
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose+walk_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
  left_arm_pose: walk_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18132739568366485, volume: 0.1014676380530039, height: 0.8394383394383396}
- {id: 1, label: LEG_B, length: 0.23425832326008578, volume: 0.2500263963678598, height: 0.2700617283950617}
- {id: 2, label: BODY, length: 0.08106499958346687, volume: 0.21043184457818603, height: 0.6785714285714285}
- {id: 3, label: UNLABELED, length: 0.010806563319304366, volume: 0.004645760743321719,
  height: 0.7976190476190477}
- {id: 4, label: HEAD, length: 0.07062666097992264, volume: 0.10558547143912998, height: 0.9047619047619048}
- {id: 5, label: LEG_A, length: 0.23425832326008578, volume: 0.2415795586527294, height: 0.2700617283950617}
- {id: 6, label: ARM_A, length: 0.14377595264895382, volume: 0.08341252243691268,
  height: 0.7210317460317461}
- {id: 7, label: UNLABELED, length: 0.016209844978956528, volume: 0.0008446837715130398,
  height: 0.5416666666666666}
- {id: 8, label: UNLABELED, length: 0.02767193628555942, volume: 0.0020061239573434695,
  height: 0.5238095238095238}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
