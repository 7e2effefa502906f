id: syn-1941
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat+arm_raised_l+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
  left_arm_pose: arm_raised_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.2437776404641372, volume: 0.2649757150566649, height: 0.1958874458874459}
- {id: 1, label: ARM_B, length: 0.11202637332006132, volume: 0.09480122324159022,
  height: 0.5017088174982912}
- {id: 2, label: BODY, length: 0.06284858774606751, volume: 0.11872638963842419, height: 0.4668664668664669}
- {id: 3, label: UNLABELED, length: 0.013018928545049548, volume: 0.005846375247346645,
  height: 0.5584415584415584}
- {id: 4, label: HEAD_UPARM, length: 0.09350169114114258, volume: 0.15713257780176293,
  height: 0.6818181818181819}
- {id: 5, label: LEG_A, length: 0.24320822723979946, volume: 0.25679078971037955,
  height: 0.19552669552669555}
- {id: 6, label: ARM_A, length: 0.20452435382254838, volume: 0.100827486958086, height: 0.7667584940312212}
- {id: 7, label: UNLABELED, length: 0.02709419772119412, volume: 0.0008994423457456378,
  height: 0.985930735930736}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
