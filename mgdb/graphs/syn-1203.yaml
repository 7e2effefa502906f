id: syn-1203
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1819011065646248, volume: 0.08809439318665721, height: 0.6954459203036054}
- {id: 1, label: HEAD, length: 0.07713413581471008, volume: 0.12038679914833215, height: 0.7810924369747898}
- {id: 2, label: BODY, length: 0.08414452786557756, volume: 0.17148687012065295, height: 0.5953781512605043}
- {id: 3, label: LEG_B, length: 0.2098839265853838, volume: 0.20697303051809796, height: 0.38725490196078444}
- {id: 4, label: ARM_A, length: 0.1758661125062003, volume: 0.11621717530163238, height: 0.8363083164300202}
- {id: 5, label: LEG_A, length: 0.2710701906635036, volume: 0.2968417317246274, height: 0.25343137254901965}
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
