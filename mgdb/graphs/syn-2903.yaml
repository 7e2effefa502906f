id: syn-2903
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+t_pose+hands_on_head+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: t_pose
  left_arm_pose: hands_on_head
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_A, length: 0.17288084891809832, volume: 0.10324578261797991,
  height: 0.8026578073089701}
- {id: 1, label: LEG_B, length: 0.24219827475591213, volume: 0.25998291693358955,
  height: 0.26421188630490955}
- {id: 2, label: BODY, length: 0.07054201476626402, volume: 0.17979927396967754, height: 0.6627906976744186}
- {id: 3, label: UNLABELED, length: 0.012281721808231425, volume: 0.005551996583386717,
  height: 0.7674418604651163}
- {id: 4, label: LEG_A, length: 0.2421982747559121, volume: 0.24909246209694638, height: 0.26421188630490955}
- {id: 5, label: HEAD_UPARM, length: 0.25989886499558185, volume: 0.2023275677984198,
  height: 0.8909302325581394}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
