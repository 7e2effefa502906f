id: syn-1636
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: LEG_B, length: 0.223669674496808, volume: 0.24740622505985632, height: 0.43524970963995363}
- {id: 1, label: ARM_B, length: 0.20792223067013962, volume: 0.10055865921787709,
  height: 0.8323412698412699}
- {id: 2, label: BODY, length: 0.013322930134889504, volume: 0.010109071561585527,
  height: 0.7142857142857143}
- {id: 3, label: LEG_A, length: 0.2751295094420722, volume: 0.24793828145783448, height: 0.2415966386554622}
- {id: 4, label: LOWBODY, length: 0.08109995543476801, volume: 0.15230114392125563,
  height: 0.619047619047619}
- {id: 5, label: HEAD_UPARM, length: 0.09718215474586771, volume: 0.15429635541367384,
  height: 0.8273809523809524}
- {id: 6, label: ARM_A, length: 0.10167354507545497, volume: 0.087390263367917, height: 0.6607142857142858}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 6]
