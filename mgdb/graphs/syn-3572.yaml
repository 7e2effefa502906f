id: syn-3572
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l+walk_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
  left_arm_pose: walk_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.2125513466806033, volume: 0.11674449633088725, height: 0.822434875066454}
- {id: 1, label: LEG_B, length: 0.25327765223496074, volume: 0.2698162411304506, height: 0.22850297850297846}
- {id: 2, label: BODY, length: 0.06510056113057873, volume: 0.1462793377403117, height: 0.5658810325476992}
- {id: 3, label: HEAD, length: 0.09222415336756132, volume: 0.12960155255018496, height: 0.746943115364168}
- {id: 4, label: LEG_A, length: 0.20731922758666496, volume: 0.22857662684213717,
  height: 0.3836780503447169}
- {id: 5, label: ARM_A, length: 0.169527058999631, volume: 0.10898174540602824, height: 0.5674931129476584}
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
