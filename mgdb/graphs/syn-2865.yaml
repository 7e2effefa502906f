id: syn-2865
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+t_pose+reach_side_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: t_pose
  left_arm_pose: reach_side_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.18429927968394758, volume: 0.09648838465694218,
  height: 0.681327160493827}
- {id: 1, label: LOWBODY, length: 0.07638061463303186, volume: 0.17817396002160993,
  height: 0.5889756944444445}
- {id: 2, label: BODY, length: 0.013187779110097093, volume: 0.014046461372231223,
  height: 0.6863425925925927}
- {id: 3, label: HEAD, length: 0.0756455548943286, volume: 0.11528903295515937, height: 0.7708333333333335}
- {id: 4, label: ARM_A, length: 0.15891603193384773, volume: 0.0834143706104808, height: 0.8489583333333334}
- {id: 5, label: LEG_B, length: 0.24578536987237362, volume: 0.2525121555915721, height: 0.2366898148148148}
- {id: 6, label: LEG_A, length: 0.24578536987237362, volume: 0.2600756347920043, height: 0.2366898148148148}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
