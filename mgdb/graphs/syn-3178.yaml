id: syn-3178
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r+walk_r+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
  left_arm_pose: walk_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.21540331614723976, volume: 0.23228375488533295,
  height: 0.4125977594588882}
- {id: 1, label: ARM_B, length: 0.1757181154812697, volume: 0.10264729739694713, height: 0.703070345899728}
- {id: 2, label: BODY, length: 0.083456620537009, volume: 0.18162377405796032, height: 0.6869832270257501}
- {id: 3, label: HEAD, length: 0.08384538299868731, volume: 0.12373718752304402, height: 0.9029057406094968}
- {id: 4, label: LEG_A, length: 0.2683368187954143, volume: 0.257208170488902, height: 0.26786390846404484}
- {id: 5, label: ARM_A, length: 0.17323974604037995, volume: 0.10249981564781359,
  height: 0.706425702811245}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
