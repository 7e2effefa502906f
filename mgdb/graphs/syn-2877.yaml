id: syn-2877
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.1390948537453408, volume: 0.09579114552312885, height: 0.646875}
- {id: 1, label: LEG_B, length: 0.31904552547135995, volume: 0.25938058368076233,
  height: 0.24558423913043476}
- {id: 2, label: BODY_ARM, length: 0.08950462053133829, volume: 0.18741314274369666,
  height: 0.6015625}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.11744859891101414, volume: 0.20329561246773875,
  height: 0.859375}
- {id: 4, label: LEG_A, length: 0.33490640134094685, volume: 0.25411951558467344,
  height: 0.249002659574468}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
