id: syn-1589
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16224637506101597, volume: 0.10932121712790858,
  height: 0.8544401544401544}
- {id: 1, label: LEG_B, length: 0.2288424930497293, volume: 0.2143742255266419, height: 0.2671734234234234}
- {id: 2, label: BODY, length: 0.011614873791225593, volume: 0.010601679746661161,
  height: 0.7837837837837838}
- {id: 3, label: LOWBODY, length: 0.08442815705885134, volume: 0.20804075450915602,
  height: 0.6756756756756757}
- {id: 4, label: HEAD, length: 0.08592425175261359, volume: 0.12322731653586674, height: 0.8986486486486487}
- {id: 5, label: LEG_A, length: 0.23705544907013074, volume: 0.2459038964615173, height: 0.27945945945945944}
- {id: 6, label: ARM_A, length: 0.1898884002164334, volume: 0.0885309100922484, height: 0.8596096096096095}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
