id: syn-1207
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+t_pose+reach_side_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: t_pose
  left_arm_pose: reach_side_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.016640225337430356, volume: 0.004105520614954577,
  height: 0.6647058823529411}
- {id: 1, label: ARM_B, length: 0.1322840050437653, volume: 0.08158630328441648, height: 0.6724705882352942}
- {id: 2, label: UNLABELED, length: 0.01982207783180206, volume: 0.0006114605171208944,
  height: 0.6823529411764706}
- {id: 3, label: BODY, length: 0.0867098203698809, volume: 0.20178197064989517, height: 0.5764705882352941}
- {id: 4, label: UNLABELED, length: 0.012293733999023714, volume: 0.0058525506638714185,
  height: 0.6823529411764706}
- {id: 5, label: HEAD, length: 0.07621646203196236, volume: 0.12744584206848356, height: 0.7756862745098041}
- {id: 6, label: ARM_A, length: 0.16587335134733874, volume: 0.110062893081761, height: 0.8361054766734278}
- {id: 7, label: LEG_B, length: 0.24667108826658413, volume: 0.233927323549965, height: 0.22046035805626593}
- {id: 8, label: LEG_A, length: 0.2434892357722124, volume: 0.23462613556953177, height: 0.22046035805626593}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [7, 8]
