id: syn-0705
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+t_pose+walk_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: t_pose
  left_arm_pose: walk_r
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1899872427265438, volume: 0.09945730424188724, height: 0.8968058968058967}
- {id: 1, label: LEG_B, length: 0.26153379130538534, volume: 0.25119060804075755,
  height: 0.2723787617404637}
- {id: 2, label: BODY, length: 0.07712917217250559, volume: 0.1810831764314985, height: 0.675975975975976}
- {id: 3, label: HEAD, length: 0.08633572048177875, volume: 0.12847491416546683, height: 0.897804054054054}
- {id: 4, label: ARM_A, length: 0.1306190058666761, volume: 0.11219404142208439, height: 0.7078507078507079}
- {id: 5, label: LEG_A, length: 0.2543950674471103, volume: 0.22759995569830543, height: 0.26596161378770067}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
