id: syn-2804
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l+walk_l+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
  left_arm_pose: walk_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18389082946989468, volume: 0.10199722311225035,
  height: 0.7898954703832752}
- {id: 1, label: LEG_B, length: 0.2568746354678056, volume: 0.25728933034283885, height: 0.2706703482129161}
- {id: 2, label: BODY, length: 0.07913052389064268, volume: 0.19758624372530173, height: 0.6953610712577715}
- {id: 3, label: HEAD, length: 0.0741138544828688, volume: 0.10936665598632916, height: 0.9077743902439025}
- {id: 4, label: LEG_A, length: 0.223601387613472, volume: 0.24308448146961442, height: 0.45857118145649534}
- {id: 5, label: ARM_A, length: 0.18238876907531626, volume: 0.09067606536366549,
  height: 0.6910569105691059}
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
