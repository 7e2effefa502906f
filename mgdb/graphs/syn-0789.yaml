id: syn-0789
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l+upper_arm_on_body_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.23434782350097838, volume: 0.18871637874480648,
  height: 0.6825086805555556}
- {id: 1, label: LEG_B, length: 0.24065157821543523, volume: 0.20730373933960203,
  height: 0.2506334459459459}
- {id: 2, label: BODY, length: 0.013495627819455952, volume: 0.013120489831620381,
  height: 0.7343749999999999}
- {id: 3, label: HEAD_UPARM, length: 0.10005946681174992, volume: 0.16367811064946425,
  height: 0.8749999999999999}
- {id: 4, label: LOWBODY, length: 0.07923293937369852, volume: 0.13065821123988627,
  height: 0.6166294642857143}
- {id: 5, label: LEG_A, length: 0.2472663194872161, volume: 0.2196588672643779, height: 0.2570503048780487}
- {id: 6, label: ARM_A, length: 0.08494624479146604, volume: 0.07686420293024272,
  height: 0.6777343749999999}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
