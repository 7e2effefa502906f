id: syn-0230
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.20008485373786694, volume: 0.10178306092124814,
  height: 0.5844054580896686}
- {id: 1, label: LEG_B, length: 0.13885688316007708, volume: 0.06939078751857355,
  height: 0.14518179506737858}
- {id: 2, label: LEG_A, length: 0.09785618828591074, volume: 0.1824665676077266, height: 0.39571150097465885}
- {id: 3, label: HEAD, length: 0.0812278045989478, volume: 0.10980683506686478, height: 0.8760233918128657}
- {id: 4, label: BODY, length: 0.07554543221434548, volume: 0.19301634472511145, height: 0.5976608187134502}
- {id: 5, label: LEG_A, length: 0.23049446622831762, volume: 0.24160475482912333,
  height: 0.2442289935364727}
- {id: 6, label: ARM_A, length: 0.17593437177453422, volume: 0.10193164933135215,
  height: 0.7937267410951622}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
