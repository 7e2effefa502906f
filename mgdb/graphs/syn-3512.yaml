id: syn-3512
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_r+t_pose+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_r
  left_arm_pose: t_pose
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.20917438081928208, volume: 0.11152782047340917,
  height: 0.8239247311827957}
- {id: 1, label: LEG_B, length: 0.19961419783263165, volume: 0.22305564094681835,
  height: 0.40834613415258575}
- {id: 2, label: BODY, length: 0.07143514604910979, volume: 0.156347986474024, height: 0.5974462365591399}
- {id: 3, label: HEAD, length: 0.08562474049378702, volume: 0.12456194282201047, height: 0.7951329937747595}
- {id: 4, label: LEG_A, length: 0.24191917186429288, volume: 0.2733476790654781, height: 0.24317617866004956}
- {id: 5, label: ARM_A, length: 0.19223236294089655, volume: 0.11115893021826008,
  height: 0.7532258064516129}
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
