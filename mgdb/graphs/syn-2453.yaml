id: syn-2453
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_r+reach_side_l+rest
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_r
  left_arm_pose: reach_side_l
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.1410761983347642, volume: 0.10284065015950172, height: 0.5782608695652174}
- {id: 1, label: BODY, length: 0.08152329499560843, volume: 0.18919945313686767, height: 0.5442028985507246}
- {id: 2, label: HEAD, length: 0.08726964146760535, volume: 0.1280571168160413, height: 0.727621483375959}
- {id: 3, label: ARM_A, length: 0.18310775863751413, volume: 0.11195503569801, height: 0.8043478260869563}
- {id: 4, label: LEG_B, length: 0.23862813143217507, volume: 0.23925262038584227,
  height: 0.22086031452358917}
- {id: 5, label: LEG_A, length: 0.2364977784784337, volume: 0.22694819990885612, height: 0.23369565217391303}
- {id: 6, label: UNLABELED, length: 0.03189719665389917, volume: 0.001746923894880753,
  height: 0.9891304347826086}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 6]
- [4, 5]
