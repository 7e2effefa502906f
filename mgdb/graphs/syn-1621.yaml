id: syn-1621
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_r+reach_side_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_r
  left_arm_pose: reach_side_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18633126535811087, volume: 0.11156296597532872,
  height: 0.6375968992248062}
- {id: 1, label: HEAD, length: 0.08785291827303786, volume: 0.11264741764945099, height: 0.7845203488372092}
- {id: 2, label: BODY, length: 0.10183037357276456, volume: 0.2301748678324522, height: 0.5817013463892289}
- {id: 3, label: ARM_A, length: 0.1513746142458369, volume: 0.08133387555917039, height: 0.8486218776916451}
- {id: 4, label: LEG_B, length: 0.24921898854014474, volume: 0.2505083367222448, height: 0.2296511627906977}
- {id: 5, label: LEG_A, length: 0.2233918400101051, volume: 0.21377253626135284, height: 0.23769605191995669}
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
