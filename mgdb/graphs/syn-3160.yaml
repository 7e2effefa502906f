id: syn-3160
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_r+arm_raised_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_r
  left_arm_pose: arm_raised_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.02656501547776203, volume: 0.002515052206386708,
  height: 0.7760416666666667}
- {id: 1, label: ARM_B, length: 0.15476180096591155, volume: 0.1001448060361253, height: 0.732421875}
- {id: 2, label: UNLABELED, length: 0.018748451696057884, volume: 0.001066991845133755,
  height: 0.7708333333333334}
- {id: 3, label: LEG_B, length: 0.23485039702531493, volume: 0.24639890252267357,
  height: 0.22527777777777777}
- {id: 4, label: BODY, length: 0.07515139656871475, volume: 0.20402408353021873, height: 0.5673225308641975}
- {id: 5, label: UNLABELED, length: 0.011885944089938646, volume: 0.0038868988644158216,
  height: 0.6666666666666667}
- {id: 6, label: HEAD, length: 0.07379987956991718, volume: 0.11614968371313161, height: 0.7604166666666666}
- {id: 7, label: LEG_A, length: 0.2310321733851182, volume: 0.23260422223915858, height: 0.22946217494089832}
- {id: 8, label: ARM_A, length: 0.17320494122126479, volume: 0.09320935904275587,
  height: 0.8431547619047618}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
