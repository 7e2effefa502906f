id: syn-0753
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_r+reach_side_l+rest
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_r
  left_arm_pose: reach_side_l
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.1882166041339137, volume: 0.11865921787709498, height: 0.5848694316436253}
- {id: 1, label: HEAD, length: 0.07384045704642925, volume: 0.11374301675977655, height: 0.7735042735042735}
- {id: 2, label: LOWBODY, length: 0.0891233495398951, volume: 0.22100558659217875,
  height: 0.5714285714285714}
- {id: 3, label: BODY, length: 0.014639287863680728, volume: 0.010949720670391062,
  height: 0.6812169312169312}
- {id: 4, label: LEG_B, length: 0.24473979577994603, volume: 0.23821229050279327,
  height: 0.22857142857142848}
- {id: 5, label: ARM_A, length: 0.15415687775296702, volume: 0.07944134078212291,
  height: 0.8510378510378512}
- {id: 6, label: LEG_A, length: 0.23528362788316817, volume: 0.21798882681564247,
  height: 0.2380952380952381}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
