id: syn-1547
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_r+arms_forward+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_r
  left_arm_pose: arms_forward
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.18541252489501195, volume: 0.09561535309383964,
  height: 0.835374149659864}
- {id: 1, label: LEG_B, length: 0.20605684852042186, volume: 0.252287938806174, height: 0.43524970963995363}
- {id: 2, label: BODY, length: 0.07228158881688132, volume: 0.1820789509629832, height: 0.625}
- {id: 3, label: UNLABELED, length: 0.013653057419547313, volume: 0.008468788416882941,
  height: 0.7261904761904762}
- {id: 4, label: HEAD, length: 0.08021595719358514, volume: 0.11132358967354188, height: 0.8333333333333333}
- {id: 5, label: LEG_A, length: 0.25346448855055725, volume: 0.2600737604152438, height: 0.2415966386554622}
- {id: 6, label: ARM_A, length: 0.18891553460399518, volume: 0.09015161863133452,
  height: 0.7701719576719578}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
