id: syn-1231
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.030771056152610214, volume: 0.0007159477358152854,
  height: 0.9876543209876543}
- {id: 1, label: ARM_B, length: 0.20273959407545902, volume: 0.09477358152854841,
  height: 0.8357650579872803}
- {id: 2, label: LEG_B, length: 0.23122320633938553, volume: 0.23366744227671377,
  height: 0.412388997184319}
- {id: 3, label: BODY, length: 0.03410689605116383, volume: 0.05888670127080722, height: 0.6851851851851853}
- {id: 4, label: HEAD_UPARM, length: 0.09802564449710377, volume: 0.17137998926078393,
  height: 0.8148148148148149}
- {id: 5, label: LOWARM_A, length: 0.05506319577007686, volume: 0.098174333273671,
  height: 0.5979423868312757}
- {id: 6, label: LEG_A, length: 0.27341226719111617, volume: 0.26919634866654735,
  height: 0.2545178028269815}
- {id: 7, label: ARM_A, length: 0.07465813992308455, volume: 0.07320565598711293,
  height: 0.6553497942386831}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [5, 6]
- [5, 7]
