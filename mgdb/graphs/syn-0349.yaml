id: syn-0349
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: LEG_B, length: 0.25056011487218044, volume: 0.23526674937965264,
  height: 0.41269841269841273}
- {id: 1, label: ARM_B, length: 0.20225684297076343, volume: 0.10514888337468983,
  height: 0.8339538346984361}
- {id: 2, label: LOWBODY, length: 0.0772091560079487, volume: 0.16035980148883378,
  height: 0.6259795057263411}
- {id: 3, label: BODY, length: 0.015403234181702937, volume: 0.013182382133995038,
  height: 0.7215189873417721}
- {id: 4, label: LEG_A, length: 0.2775084862171797, volume: 0.2551178660049628, height: 0.2485782425243073}
- {id: 5, label: HEAD_UPARM, length: 0.08763094254788263, volume: 0.14888337468982632,
  height: 0.8291139240506329}
- {id: 6, label: ARM_A, length: 0.08943122320234194, volume: 0.0820409429280397, height: 0.6616033755274262}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
