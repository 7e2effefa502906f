id: syn-1617
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: LOWARM_A, length: 0.03761876242959853, volume: 0.011400651465798045,
  height: 0.3487654320987654}
- {id: 1, label: ARM_B, length: 0.14950285516439435, volume: 0.09432681867535288,
  height: 0.5522633744855968}
- {id: 2, label: LEG_B, length: 0.034885523733995755, volume: 0.011536373507057546,
  height: 0.3668430335097002}
- {id: 3, label: LEG_A, length: 0.04549094477424029, volume: 0.09704125950054289,
  height: 0.4017489711934157}
- {id: 4, label: LEG_B, length: 0.013879703213512383, volume: 0.012893593919652552,
  height: 0.345679012345679}
- {id: 5, label: LEG_A, length: 0.17530132973195936, volume: 0.10586319218241041,
  height: 0.1683501683501684}
- {id: 6, label: BODY, length: 0.08578718911666035, volume: 0.2262486427795874, height: 0.5550714112805616}
- {id: 7, label: UNLABELED, length: 0.011332730218124401, volume: 0.007736156351791531,
  height: 0.6666666666666667}
- {id: 8, label: HEAD, length: 0.07924425005249378, volume: 0.10993485342019545, height: 0.771604938271605}
- {id: 9, label: ARM_A, length: 0.14578087916333152, volume: 0.08441910966340935,
  height: 0.8395061728395061}
- {id: 10, label: LEG_A, length: 0.22117583240168925, volume: 0.23859934853420195,
  height: 0.24614795674227205}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [3, 10]
- [4, 5]
- [6, 7]
- [6, 10]
- [7, 8]
- [7, 9]
- [8, 9]
