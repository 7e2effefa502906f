id: syn-0775
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+lunge_l+arm_on_body_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_A, length: 0.2559741565411206, volume: 0.1802383869889718, height: 0.6825086805555556}
- {id: 1, label: LEG_B, length: 0.2628596409973843, volume: 0.20998106271582934, height: 0.2506334459459459}
- {id: 2, label: BODY_ARM, length: 0.10178813158946849, volume: 0.209089896401916,
  height: 0.63232421875}
- {id: 3, label: HEAD_UPARM, length: 0.10929326007154065, volume: 0.17255207753146928,
  height: 0.8749999999999999}
- {id: 4, label: LEG_A, length: 0.27008481080048585, volume: 0.2281385763618135, height: 0.2570503048780487}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
