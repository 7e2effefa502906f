id: syn-1202
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: UNLABELED, length: 0.017201777233433198, volume: 0.0007266781724043963,
  height: 0.9176470588235295}
- {id: 1, label: UNLABELED, length: 0.030905445387765716, volume: 0.0032700517758197834,
  height: 0.9372549019607844}
- {id: 2, label: ARM_B, length: 0.1579411646867071, volume: 0.0921972931238078, height: 0.7791855203619911}
- {id: 3, label: BODY, length: 0.08005780045730967, volume: 0.16422926696339357, height: 0.5890196078431372}
- {id: 4, label: HEAD, length: 0.08540202490114474, volume: 0.12389862839494957, height: 0.7756862745098041}
- {id: 5, label: ARM_A, length: 0.17185371255647847, volume: 0.11481515123989461,
  height: 0.8356997971602435}
- {id: 6, label: LEG_B, length: 0.2539051856082985, volume: 0.2748660187119629, height: 0.2478097622027534}
- {id: 7, label: LEG_A, length: 0.20273288916886262, volume: 0.22599691161776728,
  height: 0.3928792569659444}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [6, 7]
