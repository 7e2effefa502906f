id: syn-2065
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r+hands_on_hips+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1754612915794476, volume: 0.10337491538535924, height: 0.8491214667685257}
- {id: 1, label: LEG_B, length: 0.2261029244140819, volume: 0.24165941398317378, height: 0.4574628270280444}
- {id: 2, label: BODY, length: 0.07309593134609421, volume: 0.16091287109563873, height: 0.6877344877344875}
- {id: 3, label: UNLABELED, length: 0.012905219222036237, volume: 0.0040615027560197275,
  height: 0.7922077922077921}
- {id: 4, label: HEAD, length: 0.07002141160516444, volume: 0.1173000676917126, height: 0.9025974025974025}
- {id: 5, label: ARM_A, length: 0.19087008517316742, volume: 0.15433710472874965,
  height: 0.7345301757066462}
- {id: 6, label: UNLABELED, length: 0.015859147072555032, volume: 0.006188956580601489,
  height: 0.5728715728715728}
- {id: 7, label: LEG_A, length: 0.2356839895874533, volume: 0.2121651677787448, height: 0.2509939040551285}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
