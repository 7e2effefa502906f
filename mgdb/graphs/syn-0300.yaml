id: syn-0300
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r+knee_raised_r+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.143250237613982, volume: 0.09276582475834114, height: 0.7123287671232877}
- {id: 1, label: LEG_B, length: 0.23831167882262738, volume: 0.23994387277829746,
  height: 0.39664321856102686}
- {id: 2, label: HEAD, length: 0.08253520112883411, volume: 0.11693171188026193, height: 0.9031963470319636}
- {id: 3, label: BODY, length: 0.08214509317745958, volume: 0.18974119114437168, height: 0.6852359208523591}
- {id: 4, label: LEG_A, length: 0.26812936962539713, volume: 0.26333021515434984,
  height: 0.26900933095096274}
- {id: 5, label: ARM_A, length: 0.18562841963169974, volume: 0.09728718428437792,
  height: 0.8223329182233291}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
