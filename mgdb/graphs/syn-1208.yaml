id: syn-1208
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l+reach_side_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
  left_arm_pose: reach_side_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.15772711395005445, volume: 0.09820156695156695,
  height: 0.7197679607318161}
- {id: 1, label: HEAD, length: 0.09152617164336038, volume: 0.11805555555555554, height: 0.7522590361445782}
- {id: 2, label: BODY, length: 0.08098392011829997, volume: 0.19907407407407407, height: 0.5550200803212852}
- {id: 3, label: ARM_A, length: 0.2045948149679083, volume: 0.1229522792022792, height: 0.8411829134720702}
- {id: 4, label: LEG_B, length: 0.23038856010947847, volume: 0.22471509971509973,
  height: 0.23493975903614459}
- {id: 5, label: LEG_A, length: 0.23477941921089832, volume: 0.23700142450142447,
  height: 0.22403901319563968}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
