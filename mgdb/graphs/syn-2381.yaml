id: syn-2381
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l+walk_l+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
  left_arm_pose: walk_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18067462125471195, volume: 0.11184913727286608,
  height: 0.7832919768403639}
- {id: 1, label: LEG_B, length: 0.24866654939245314, volume: 0.25194686211635364,
  height: 0.2764423076923077}
- {id: 2, label: BODY, length: 0.07449976809784897, volume: 0.15895556573522676, height: 0.6675213675213676}
- {id: 3, label: HEAD, length: 0.09410820537573965, volume: 0.12902733241716294, height: 0.8903133903133903}
- {id: 4, label: LEG_A, length: 0.22031305294585843, volume: 0.23362345396243703,
  height: 0.4682692307692307}
- {id: 5, label: ARM_A, length: 0.18173780293338782, volume: 0.11459764849595358,
  height: 0.6871794871794873}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
