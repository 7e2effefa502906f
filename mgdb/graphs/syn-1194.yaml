id: syn-1194
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+t_pose+lunge_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: t_pose
  left_arm_pose: lunge_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.15955139270089466, volume: 0.095296380486099, height: 0.8385416666666667}
- {id: 1, label: BODY, length: 0.049100915271416995, volume: 0.032610596258087085,
  height: 0.768939393939394}
- {id: 2, label: LEG_B, length: 0.2233054761778239, volume: 0.24165063822346566, height: 0.2602657004830917}
- {id: 3, label: LOWBODY, length: 0.06228130490260833, volume: 0.16742437489071518,
  height: 0.6675925925925928}
- {id: 4, label: HEAD, length: 0.11128263689114239, volume: 0.13324007693652737, height: 0.9230324074074074}
- {id: 5, label: LEG_A, length: 0.2204250207041958, volume: 0.23063472635076068, height: 0.2602657004830917}
- {id: 6, label: ARM_A, length: 0.17405325335191787, volume: 0.09914320685434519,
  height: 0.8876633986928105}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
