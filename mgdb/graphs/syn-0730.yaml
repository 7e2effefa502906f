id: syn-0730
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1252937285086655, volume: 0.09199824137173004, height: 0.6716791979949874}
- {id: 1, label: BODY, length: 0.01934165706087147, volume: 0.012969883490877115,
  height: 0.7857142857142857}
- {id: 2, label: HEAD, length: 0.08148802631121635, volume: 0.14376786106836667, height: 0.9064625850340138}
- {id: 3, label: LEG_B, length: 0.23554623578744915, volume: 0.2420312156517916, height: 0.42316602316602325}
- {id: 4, label: LOWBODY, length: 0.06382018909871301, volume: 0.13244669158056716,
  height: 0.6865800865800866}
- {id: 5, label: LEG_A, length: 0.2756203895418387, volume: 0.2728072103759068, height: 0.28154761904761916}
- {id: 6, label: ARM_A, length: 0.1988897736912459, volume: 0.1039788964607606, height: 0.8545578231292517}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
