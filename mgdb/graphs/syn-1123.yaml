id: syn-1123
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat+arm_raised_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
  left_arm_pose: arm_raised_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16021647835180852, volume: 0.1362784252995354, height: 0.4601190476190476}
- {id: 1, label: LEG_B, length: 0.1547360948781351, volume: 0.08321786616676176, height: 0.13276190476190475}
- {id: 2, label: LEG_A, length: 0.08272551085158719, volume: 0.1729562311516831, height: 0.34206349206349207}
- {id: 3, label: LOWBODY, length: 0.04620317770943165, volume: 0.08729317792811149,
  height: 0.4652380952380953}
- {id: 4, label: LEG_A, length: 0.23654345270932023, volume: 0.25177276061618714,
  height: 0.20000000000000004}
- {id: 5, label: LOWBODY, length: 0.04553304246079808, volume: 0.07694188605428315,
  height: 0.5863945578231291}
- {id: 6, label: HEAD, length: 0.07591625255827048, volume: 0.12470453989730215, height: 0.7282051282051283}
- {id: 7, label: BODY, length: 0.025153662724327095, volume: 0.022169695981742604,
  height: 0.6630952380952381}
- {id: 8, label: UNLABELED, length: 0.02973603666354146, volume: 0.006112967642024614,
  height: 0.7214285714285715}
- {id: 9, label: ARM_A, length: 0.1432362910927801, volume: 0.03855244926236857, height: 0.8363095238095237}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
- [7, 8]
- [7, 9]
- [8, 9]
