id: syn-1090
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: rest+kick_r+rest+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: kick_r
  left_arm_pose: rest
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD, length: 0.0824497180151215, volume: 0.022037603847835596, height: 0.9377777777777777}
- {id: 1, label: ARM_B, length: 0.0879048268434561, volume: 0.09086139046786185, height: 0.8408888888888887}
- {id: 2, label: LOWARM_A, length: 0.08264492834995465, volume: 0.044162658504591175,
  height: 0.9766666666666666}
- {id: 3, label: LEG_B, length: 0.2038581506282949, volume: 0.23200699606471362, height: 0.4053086419753087}
- {id: 4, label: HEAD, length: 0.07540457901469877, volume: 0.07984258854394405, height: 0.8791111111111113}
- {id: 5, label: BODY, length: 0.07345360663485043, volume: 0.17595102754700484, height: 0.6669629629629629}
- {id: 6, label: LEG_A, length: 0.22658465026429656, volume: 0.25089637079142985,
  height: 0.26824691358024677}
- {id: 7, label: ARM_A, length: 0.16769954024932707, volume: 0.10424136423261916,
  height: 0.7274074074074074}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
