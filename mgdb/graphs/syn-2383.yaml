id: syn-2383
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.16524619359136064, volume: 0.11473774230330673,
  height: 0.6597118728266269}
- {id: 1, label: LEG_B, length: 0.23932739368571745, volume: 0.25855188141391106,
  height: 0.2724856003544528}
- {id: 2, label: ARM_A, length: 0.03402898492652798, volume: 0.03534777651083239,
  height: 0.721311475409836}
- {id: 3, label: BODY, length: 0.070125087506982, volume: 0.08993728620296465, height: 0.5828779599271403}
- {id: 4, label: LEG_A, length: 0.25354557154524626, volume: 0.27565564424173317,
  height: 0.27825711820534943}
- {id: 5, label: HEAD_UPARM, length: 0.08845483213197164, volume: 0.13846921322690992,
  height: 0.8845173041894354}
- {id: 6, label: ARM_A, length: 0.14927193661219404, volume: 0.08730045610034207,
  height: 0.6418281172379534}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
