id: syn-1955
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.18234814335972435, volume: 0.10513165481453007,
  height: 0.8336917562724013}
- {id: 1, label: BODY, length: 0.07835769616619158, volume: 0.1507783970786085, height: 0.5896296296296296}
- {id: 2, label: LEG_B, length: 0.2787776514793466, volume: 0.278973669037094, height: 0.2316239316239316}
- {id: 3, label: HEAD, length: 0.08177197067322024, volume: 0.13290409379204307, height: 0.7715277777777777}
- {id: 4, label: LEG_A, length: 0.22061007659209966, volume: 0.23015567941572168,
  height: 0.38333333333333336}
- {id: 5, label: ARM_A, length: 0.15813446172941753, volume: 0.1020565058620027, height: 0.5849206349206348}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
