id: syn-1642
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.20546442819354233, volume: 0.08991141081581383,
  height: 0.886136136136136}
- {id: 1, label: LEG_B, length: 0.26364878420519555, volume: 0.24381859050641277,
  height: 0.2608778991757714}
- {id: 2, label: BODY, length: 0.015299066695056329, volume: 0.01520560624090969,
  height: 0.7867867867867866}
- {id: 3, label: LOWBODY, length: 0.088569134729523, volume: 0.19026841200581776,
  height: 0.6683558558558559}
- {id: 4, label: HEAD_UPARM, length: 0.08178930928152227, volume: 0.15470051566838555,
  height: 0.905105105105105}
- {id: 5, label: ARM_A, length: 0.10555696150793901, volume: 0.08594473092688086,
  height: 0.7256756756756757}
- {id: 6, label: LEG_A, length: 0.23967231538722145, volume: 0.22015073383577943,
  height: 0.27634611355541583}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
