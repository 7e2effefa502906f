id: syn-1911
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_l+rest+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_l
  left_arm_pose: rest
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.192779777637877, volume: 0.10696705793260128, height: 0.7988571428571428}
- {id: 1, label: LEG_B, length: 0.2240924591296685, volume: 0.2464028776978417, height: 0.3}
- {id: 2, label: BODY, length: 0.07890043303263139, volume: 0.19149943203332073, height: 0.6674509803921568}
- {id: 3, label: HEAD, length: 0.07738033040080981, volume: 0.11595986368799696, height: 0.8991666666666666}
- {id: 4, label: LEG_A, length: 0.2668072659794763, volume: 0.23523286633850812, height: 0.25730496453900703}
- {id: 5, label: ARM_A, length: 0.160039733819537, volume: 0.10393790230973116, height: 0.7517948717948717}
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
