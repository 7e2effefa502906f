id: syn-3550
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l+arms_raised+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWBODY, length: 0.048035175081348074, volume: 0.038938477206014496,
  height: 0.618181818181818}
- {id: 1, label: ARM_B, length: 0.16255597941417563, volume: 0.13143233690768585,
  height: 0.5879870129870131}
- {id: 2, label: BODY, length: 0.01612531682399047, volume: 0.011981069909542922,
  height: 0.6420454545454545}
- {id: 3, label: LEG_B, length: 0.21263580683926345, volume: 0.20673336128916311,
  height: 0.21358471074380164}
- {id: 4, label: UNLABELED, length: 0.008536376921854444, volume: 0.004552806565626311,
  height: 0.43560606060606055}
- {id: 5, label: LOWBODY, length: 0.0687332999356985, volume: 0.14035823399029534,
  height: 0.5340909090909091}
- {id: 6, label: UNLABELED, length: 0.017446043332200116, volume: 0.005631102857485174,
  height: 0.6420454545454545}
- {id: 7, label: HEAD, length: 0.11426442378034399, volume: 0.1406577607380339, height: 0.7292490118577075}
- {id: 8, label: LEG_A, length: 0.21022633659658255, volume: 0.239082250044929, height: 0.23555871212121213}
- {id: 9, label: ARM_A, length: 0.1414412412745428, volume: 0.08063260049122387, height: 0.8350378787878787}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 9]
- [7, 9]
