id: syn-1583
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.22979079275054312, volume: 0.19605003291639236,
  height: 0.2411542425283408}
- {id: 1, label: ARM_B, length: 0.194049746542092, volume: 0.15233706385780119, height: 0.6866887600110467}
- {id: 2, label: LOWBODY, length: 0.014834386024000872, volume: 0.018959842001316656,
  height: 0.5086071987480438}
- {id: 3, label: BODY, length: 0.08506535647432201, volume: 0.19328505595786702, height: 0.6347417840375587}
- {id: 4, label: HEAD, length: 0.08155549318705953, volume: 0.11323238973008558, height: 0.8862192764429717}
- {id: 5, label: LEG_A, length: 0.22699520083878597, volume: 0.230019749835418, height: 0.27710708696624187}
- {id: 6, label: ARM_A, length: 0.16770902418319653, volume: 0.09611586570111914,
  height: 0.6522468142186453}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
