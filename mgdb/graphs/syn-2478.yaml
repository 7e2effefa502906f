id: syn-2478
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l+upper_arm_on_body_l+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1796566800461114, volume: 0.11203507710916237, height: 0.840111995284409}
- {id: 1, label: ARM_A, length: 0.049125498402582526, volume: 0.08988509222860598,
  height: 0.711965811965812}
- {id: 2, label: BODY_LEGS, length: 0.2857575143946936, volume: 0.3211369821590565,
  height: 0.2947042064689123}
- {id: 3, label: HEAD_UPARM, length: 0.10249168004668109, volume: 0.1836256425763532,
  height: 0.8905508072174738}
- {id: 4, label: BODY, length: 0.021535843179514045, volume: 0.020108859993952222,
  height: 0.6324786324786326}
- {id: 5, label: LEG_A, length: 0.035366551206054246, volume: 0.038705775627456904,
  height: 0.5947293447293447}
- {id: 6, label: LOWARM_A, length: 0.14975807875381733, volume: 0.10644088297550648,
  height: 0.6622073578595317}
- {id: 7, label: LEG_B, length: 0.1763081539705457, volume: 0.12806168732990625, height: 0.4408602150537634}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
