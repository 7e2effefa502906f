id: syn-0699
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17879701717862384, volume: 0.10584834334000444,
  height: 0.8352941176470589}
- {id: 1, label: BODY, length: 0.07333403954648575, volume: 0.150655992884145, height: 0.5831932773109243}
- {id: 2, label: HEAD, length: 0.08549730883787045, volume: 0.12797420502557258, height: 0.7698529411764705}
- {id: 3, label: LEG_A, length: 0.28001359853175317, volume: 0.29197242606181895,
  height: 0.2423529411764706}
- {id: 4, label: ARM_A, length: 0.1721230107360604, volume: 0.1178563486768957, height: 0.5962236746550472}
- {id: 5, label: LEG_A, length: 0.07292778706217984, volume: 0.1257505003335557, height: 0.4817496229260934}
- {id: 6, label: LEG_B, length: 0.13730723810702647, volume: 0.07994218367800755,
  height: 0.33427450980392154}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
