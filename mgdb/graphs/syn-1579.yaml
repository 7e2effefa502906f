id: syn-1579
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.19004661358174058, volume: 0.09757712167350722,
  height: 0.7684294871794871}
- {id: 1, label: BODY, length: 0.08156146147983154, volume: 0.17833973255660004, height: 0.686698717948718}
- {id: 2, label: LEG_B, length: 0.2806397839361379, volume: 0.2904806037336158, height: 0.26651873767258377}
- {id: 3, label: HEAD, length: 0.08642307452816622, volume: 0.11041970078114657, height: 0.9030448717948717}
- {id: 4, label: LEG_A, length: 0.21396196105327012, volume: 0.22719449225473323,
  height: 0.46423751686909576}
- {id: 5, label: ARM_A, length: 0.1473671054208535, volume: 0.09598834900039721, height: 0.7131410256410257}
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
