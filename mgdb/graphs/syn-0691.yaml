id: syn-0691
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_r+walk_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_r
  left_arm_pose: walk_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.199528984811717, volume: 0.10596914822266935, height: 0.8746031746031749}
- {id: 1, label: LEG_B, length: 0.2478316871363733, volume: 0.2423429465682987, height: 0.26666666666666655}
- {id: 2, label: BODY, length: 0.08121562124214346, volume: 0.21886876816454284, height: 0.6605902777777778}
- {id: 3, label: HEAD, length: 0.0821250877142502, volume: 0.12050078247261346, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.23868521649327984, volume: 0.21965124077800133,
  height: 0.2777777777777778}
- {id: 5, label: ARM_A, length: 0.15061340260223618, volume: 0.09266711379387436,
  height: 0.7127777777777778}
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
