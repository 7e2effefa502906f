id: syn-3252
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.20213067825438463, volume: 0.10102610532669383,
  height: 0.8368421052631578}
- {id: 1, label: BODY, length: 0.02197820809145317, volume: 0.041119661988833565,
  height: 0.6421052631578947}
- {id: 2, label: HEAD_UPARM, length: 0.093348682303565, volume: 0.17277802927418137,
  height: 0.7578947368421053}
- {id: 3, label: LEG_B, length: 0.2654177352790995, volume: 0.2497359287762185, height: 0.23261093911248712}
- {id: 4, label: LOWBODY, length: 0.06318095866142358, volume: 0.12524520899351138,
  height: 0.5526315789473685}
- {id: 5, label: LEG_A, length: 0.25578968347150466, volume: 0.23736230571902822,
  height: 0.23706140350877192}
- {id: 6, label: ARM_A, length: 0.09815405393856946, volume: 0.07273275992153312,
  height: 0.6044321329639889}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
