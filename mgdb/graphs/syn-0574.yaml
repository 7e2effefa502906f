id: syn-0574
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16269222256776858, volume: 0.1143337066069429, height: 0.6211734693877551}
- {id: 1, label: HEAD, length: 0.0764653987280338, volume: 0.11287793952967527, height: 0.7735042735042735}
- {id: 2, label: LOWBODY, length: 0.09229158013283936, volume: 0.21612541993281079,
  height: 0.5714285714285714}
- {id: 3, label: BODY, length: 0.015159697384957418, volume: 0.010974244120940651,
  height: 0.6812169312169312}
- {id: 4, label: LEG_B, length: 0.2432088126697814, volume: 0.22194848824188132, height: 0.2380952380952381}
- {id: 5, label: ARM_A, length: 0.15963697403223764, volume: 0.07973124300111982,
  height: 0.8510378510378512}
- {id: 6, label: LEG_A, length: 0.2505453144843818, volume: 0.24400895856662938, height: 0.22910052910052905}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
