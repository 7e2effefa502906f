id: syn-3687
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.2261165209785191, volume: 0.11366295178868294, height: 0.8239247311827957}
- {id: 1, label: LEG_B, length: 0.2191615901411199, volume: 0.22671017794470782, height: 0.40834613415258575}
- {id: 2, label: BODY, length: 0.02541815009156725, volume: 0.029185394987993347,
  height: 0.6659498207885305}
- {id: 3, label: HEAD_UPARM, length: 0.10312542696818762, volume: 0.18213164214026228,
  height: 0.7903225806451613}
- {id: 4, label: LOWBODY, length: 0.06333615175527796, volume: 0.10436549473554582,
  height: 0.5758661887694145}
- {id: 5, label: LEG_A, length: 0.2687298913538993, volume: 0.2690721014715842, height: 0.24317617866004956}
- {id: 6, label: ARM_A, length: 0.09411226871142868, volume: 0.07487223693122344,
  height: 0.6373603204722749}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
