id: syn-1190
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat+lunge_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
  left_arm_pose: lunge_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.027392839194651738, volume: 0.000510073960724305,
  height: 0.984375}
- {id: 1, label: UNLABELED, length: 0.013696419597325869, volume: 0.00102014792144861,
  height: 0.96875}
- {id: 2, label: UNLABELED, length: 0.019852819719178346, volume: 0.000510073960724305,
  height: 0.9765625}
- {id: 3, label: ARM_B, length: 0.17559336218024763, volume: 0.1046501742752699, height: 0.7686491935483872}
- {id: 4, label: LEG_B, length: 0.2170153709485973, volume: 0.26872396497492135, height: 0.21875000000000003}
- {id: 5, label: BODY, length: 0.05611307667356698, volume: 0.14911162118507182, height: 0.5247395833333333}
- {id: 6, label: HEAD, length: 0.09060690757648582, volume: 0.12530816968460426, height: 0.7647058823529411}
- {id: 7, label: LEG_A, length: 0.2161762739598533, volume: 0.25308169684604265, height: 0.21875000000000003}
- {id: 8, label: ARM_A, length: 0.183552930150093, volume: 0.09708407719119272, height: 0.7431640624999999}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
