id: syn-1616
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18797081680987443, volume: 0.11378614660390049,
  height: 0.5555555555555556}
- {id: 1, label: LEG_B, length: 0.1477036339191006, volume: 0.08513786146603901, height: 0.29865445970314886}
- {id: 2, label: LEG_A, length: 0.07313363685919362, volume: 0.15063887020847344,
  height: 0.44382022471910115}
- {id: 3, label: LOWBODY, length: 0.07392503372207679, volume: 0.1825151311365165,
  height: 0.5837702871410736}
- {id: 4, label: BODY, length: 0.01801849187986211, volume: 0.01856086079354405, height: 0.6797752808988764}
- {id: 5, label: HEAD, length: 0.084405655166238, volume: 0.1109616677874916, height: 0.7808988764044943}
- {id: 6, label: ARM_A, length: 0.16902318485589987, volume: 0.07989240080699396,
  height: 0.8576779026217227}
- {id: 7, label: LEG_A, length: 0.24581954678775456, volume: 0.25850706119704103,
  height: 0.22254681647940075}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 7]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
