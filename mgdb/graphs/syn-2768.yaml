id: syn-2768
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+t_pose+rest+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: t_pose
  left_arm_pose: rest
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.200480092906402, volume: 0.1017841788478074, height: 0.8904761904761906}
- {id: 1, label: LEG_B, length: 0.23923326854000668, volume: 0.25935081685296646,
  height: 0.27050264550264547}
- {id: 2, label: BODY, length: 0.06967843507117637, volume: 0.17798796216680998, height: 0.6785714285714285}
- {id: 3, label: UNLABELED, length: 0.010905851154837594, volume: 0.008705932932072228,
  height: 0.7857142857142858}
- {id: 4, label: LEG_A, length: 0.23923326854000665, volume: 0.2567712811693895, height: 0.27050264550264547}
- {id: 5, label: HEAD, length: 0.0775823947638049, volume: 0.11145743766122097, height: 0.8988095238095238}
- {id: 6, label: ARM_A, length: 0.1628866890237658, volume: 0.08394239036973344, height: 0.7484126984126985}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
