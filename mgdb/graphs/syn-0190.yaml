id: syn-0190
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.16750900082259787, volume: 0.09716354858177428,
  height: 0.756164383561644}
- {id: 1, label: LEG_B, length: 0.2924746815284443, volume: 0.26131563065781527, height: 0.26900933095096274}
- {id: 2, label: LOWBODY, length: 0.07202269625471903, volume: 0.1344296922148461,
  height: 0.6643835616438356}
- {id: 3, label: BODY, length: 0.023866599058559, volume: 0.02489438744719372, height: 0.7728310502283106}
- {id: 4, label: HEAD_UPARM, length: 0.09465510593402704, volume: 0.15208207604103802,
  height: 0.8972602739726028}
- {id: 5, label: LEG_A, length: 0.2568723263013997, volume: 0.24879299939649968, height: 0.44648624568437467}
- {id: 6, label: ARM_A, length: 0.09259959010025312, volume: 0.08132166566083282,
  height: 0.7111111111111114}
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
