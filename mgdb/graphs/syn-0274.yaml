id: syn-0274
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: LEG_B, length: 0.22911282689798404, volume: 0.2571125907990315, height: 0.2207602339181286}
- {id: 1, label: ARM_B, length: 0.18232070952261556, volume: 0.10290556900726393,
  height: 0.7917833800186741}
- {id: 2, label: LOWBODY, length: 0.07088412030710917, volume: 0.150272397094431,
  height: 0.539153439153439}
- {id: 3, label: LOWBODY, length: 0.043419170053545404, volume: 0.052209443099273604,
  height: 0.4593253968253968}
- {id: 4, label: LEG_A, length: 0.21983329201973992, volume: 0.24137409200968524,
  height: 0.2207602339181286}
- {id: 5, label: BODY, length: 0.01471016624883202, volume: 0.01725181598062954, height: 0.6684303350970017}
- {id: 6, label: HEAD, length: 0.07323402134602608, volume: 0.10472154963680387, height: 0.8008314436885865}
- {id: 7, label: ARM_A, length: 0.16648569360414778, volume: 0.07415254237288135,
  height: 0.5271604938271606}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [5, 6]
- [5, 7]
- [6, 7]
