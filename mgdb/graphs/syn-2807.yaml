id: syn-2807
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19933800652245848, volume: 0.15323351385791653,
  height: 0.705955955955956}
- {id: 1, label: LEG_B, length: 0.23197775524734765, volume: 0.19985133269618774,
  height: 0.24722396815420064}
- {id: 2, label: UNLABELED, length: 0.01410275262670653, volume: 0.009875756610385472,
  height: 0.5255255255255254}
- {id: 3, label: LOWBODY, length: 0.06978861867831358, volume: 0.17871933736858872,
  height: 0.6486486486486487}
- {id: 4, label: BODY, length: 0.01812419096085739, volume: 0.013911011999575234,
  height: 0.777027027027027}
- {id: 5, label: LEG_A, length: 0.22737305786091322, volume: 0.2525220346182436, height: 0.28349626221966656}
- {id: 6, label: HEAD, length: 0.07113593556396514, volume: 0.10576616756928958, height: 0.8986486486486486}
- {id: 7, label: ARM_A, length: 0.16815968253943805, volume: 0.08612084527981309,
  height: 0.654054054054054}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
