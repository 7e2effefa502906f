id: syn-0326
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17033778362760602, volume: 0.10329389190917812,
  height: 0.7785926870748299}
- {id: 1, label: HEAD, length: 0.07708457583002612, volume: 0.1085705148704829, height: 0.779124149659864}
- {id: 2, label: BODY, length: 0.08912267392132522, volume: 0.1950751519027822, height: 0.5957010582010582}
- {id: 3, label: LEG_B, length: 0.26215809432852394, volume: 0.2655900223856732, height: 0.23378191856452712}
- {id: 4, label: ARM_A, length: 0.16374687444603706, volume: 0.08666453469779341,
  height: 0.8508470695970696}
- {id: 5, label: LEG_A, length: 0.2375499978464817, volume: 0.2408058842340902, height: 0.3881330309901739}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
