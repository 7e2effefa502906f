id: syn-1978
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.19380742651052563, volume: 0.10724581971939266,
  height: 0.8471933471933469}
- {id: 1, label: LEG_B, length: 0.23935609659325816, volume: 0.2502402460119162, height: 0.27871621621621623}
- {id: 2, label: BODY, length: 0.07571194729579975, volume: 0.17355371900826447, height: 0.6767151767151767}
- {id: 3, label: HEAD, length: 0.0801189252407182, volume: 0.12377474533922737, height: 0.8910969793322733}
- {id: 4, label: LEG_A, length: 0.23594979777723618, volume: 0.2466846050355564, height: 0.27871621621621623}
- {id: 5, label: ARM_A, length: 0.17505580658246211, volume: 0.09850086488564289,
  height: 0.8498498498498498}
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
