id: syn-1185
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+squat+kick_r+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: squat
  left_arm_pose: kick_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02807834182061565, volume: 0.0005044984444631296,
  height: 0.984375}
- {id: 1, label: UNLABELED, length: 0.014039170910307817, volume: 0.0010089968889262593,
  height: 0.96875}
- {id: 2, label: UNLABELED, length: 0.020349634231671163, volume: 0.0005044984444631296,
  height: 0.9765625}
- {id: 3, label: ARM_B, length: 0.17607390992042415, volume: 0.09896577818885059,
  height: 0.7686491935483872}
- {id: 4, label: LEG_B, length: 0.22244615545409105, volume: 0.2704111662322375, height: 0.21875000000000003}
- {id: 5, label: LOWBODY, length: 0.057242640712376676, volume: 0.14739762885731103,
  height: 0.5312499999999999}
- {id: 6, label: BODY, length: 0.018931389964090033, volume: 0.01261246111157824,
  height: 0.6484375}
- {id: 7, label: HEAD, length: 0.07867497928027785, volume: 0.10972841167073069, height: 0.7812499999999998}
- {id: 8, label: LEG_A, length: 0.2215860601604567, volume: 0.2633481880097537, height: 0.21875000000000003}
- {id: 9, label: ARM_A, length: 0.16257771754568895, volume: 0.09551837215168589,
  height: 0.6688508064516127}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 9]
- [7, 9]
