id: syn-1091
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1725502228296102, volume: 0.10600921819288633, height: 0.7286987522281638}
- {id: 1, label: LEG_B, length: 0.24947924295842572, volume: 0.2405426558831203, height: 0.22046035805626593}
- {id: 2, label: BODY, length: 0.08023800071641636, volume: 0.20314809983476823, height: 0.5771626297577855}
- {id: 3, label: HEAD, length: 0.08193806176801081, volume: 0.11705365683972518, height: 0.7808823529411765}
- {id: 4, label: LEG_A, length: 0.2462611675971035, volume: 0.22941125315244804, height: 0.22046035805626593}
- {id: 5, label: ARM_A, length: 0.1695333041304334, volume: 0.10383511609705191, height: 0.8356997971602435}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
