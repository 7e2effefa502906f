id: syn-1890
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l+t_pose+rest
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
  left_arm_pose: t_pose
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.023419085798343734, volume: 0.0006628160212101127,
  height: 0.6144444444444443}
- {id: 1, label: ARM_B, length: 0.17138574491044853, volume: 0.10510368336331787,
  height: 0.7431746031746033}
- {id: 2, label: LEG_B, length: 0.215821829181576, volume: 0.23492093551746998, height: 0.2934472934472933}
- {id: 3, label: BODY, length: 0.0812491006698133, volume: 0.1957201022630433, height: 0.6669281045751635}
- {id: 4, label: HEAD, length: 0.07621823163464812, volume: 0.11627686772085977, height: 0.8991666666666666}
- {id: 5, label: LEG_A, length: 0.26592152349529186, volume: 0.2388031436417006, height: 0.25711583924349873}
- {id: 6, label: ARM_A, length: 0.16598448430987853, volume: 0.10851245147239845,
  height: 0.8431372549019609}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
