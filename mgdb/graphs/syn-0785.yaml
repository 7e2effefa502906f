id: syn-0785
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19377471928953108, volume: 0.09932078833092081,
  height: 0.8968058968058967}
- {id: 1, label: LEG_B, length: 0.2732969156639294, volume: 0.24974947110566748, height: 0.2723787617404637}
- {id: 2, label: BODY, length: 0.0420441914755014, volume: 0.062353858144972706, height: 0.7364864864864864}
- {id: 3, label: HEAD_UPARM, length: 0.09196889594666466, volume: 0.17447945663066472,
  height: 0.891891891891892}
- {id: 4, label: LOWBODY, length: 0.05253782400440037, volume: 0.1171361763723416,
  height: 0.634134134134134}
- {id: 5, label: LEG_A, length: 0.2735990591336706, volume: 0.2281483131054448, height: 0.26596161378770067}
- {id: 6, label: ARM_A, length: 0.07277839448630255, volume: 0.06881193630998773,
  height: 0.7027027027027029}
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
