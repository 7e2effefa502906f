id: syn-3244
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_r+arm_on_body_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.029670857449900674, volume: 0.0009284332688588009,
  height: 0.9934065934065934}
- {id: 1, label: ARM_A, length: 0.2089468564222013, volume: 0.10290135396518377, height: 0.8318978318978318}
- {id: 2, label: LEG_B, length: 0.2616834716839513, volume: 0.24263056092843327, height: 0.42721770982640545}
- {id: 3, label: BODY_ARM, length: 0.10727120842654189, volume: 0.23148936170212767,
  height: 0.6314611314611314}
- {id: 4, label: HEAD_UPARM, length: 0.095784250508378, volume: 0.16572533849129595,
  height: 0.8186813186813187}
- {id: 5, label: LEG_A, length: 0.2966433555090269, volume: 0.2563249516441006, height: 0.24431543299467826}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
