id: syn-1615
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.2024482264740018, volume: 0.10734832635983263, height: 0.6585811163275953}
- {id: 1, label: HEAD, length: 0.08916789014324954, volume: 0.10917887029288703, height: 0.7388497652582161}
- {id: 2, label: BODY, length: 0.08959349673832258, volume: 0.19730648535564854, height: 0.5073184203258769}
- {id: 3, label: LEG_B, length: 0.22793615140940954, volume: 0.26569037656903766,
  height: 0.20209629872256799}
- {id: 4, label: ARM_A, length: 0.15969540614685157, volume: 0.07178347280334728,
  height: 0.8165536428447228}
- {id: 5, label: LEG_A, length: 0.23115882908816499, volume: 0.24869246861924685,
  height: 0.2017687520471667}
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
