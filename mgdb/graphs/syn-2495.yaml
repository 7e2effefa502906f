id: syn-2495
topology: ARM*2+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l+hand_on_belly_l+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.20763922019547226, volume: 0.10389303971686983,
  height: 0.7837606837606836}
- {id: 1, label: ARM_A, length: 0.10714352997469087, volume: 0.21163979551710577,
  height: 0.6794871794871795}
- {id: 2, label: HEAD_UPARM, length: 0.11260125252852765, volume: 0.1839559575304758,
  height: 0.8910256410256411}
- {id: 3, label: LEG_B, length: 0.30361756346306396, volume: 0.2589854502556036, height: 0.2764423076923077}
- {id: 4, label: LEG_A, length: 0.2689984338382452, volume: 0.24152575697994494, height: 0.4682692307692307}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
