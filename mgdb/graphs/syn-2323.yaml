id: syn-2323
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l+t_pose+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
  left_arm_pose: t_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.10222699268956473, volume: 0.07829288451423849,
  height: 0.6101651186790505}
- {id: 1, label: BODY, length: 0.06976920087472238, volume: 0.042076790142009164,
  height: 0.713235294117647}
- {id: 2, label: ARM_B, length: 0.07317882532218625, volume: 0.06439251634232475,
  height: 0.7843137254901962}
- {id: 3, label: UNLABELED, length: 0.0142254774949641, volume: 0.0059358328950334365,
  height: 0.7352941176470589}
- {id: 4, label: LEG_B, length: 0.19979310525882174, volume: 0.21782252611015104,
  height: 0.2787493375728669}
- {id: 5, label: LOWBODY, length: 0.05822294823415626, volume: 0.11135321962581712,
  height: 0.6241830065359477}
- {id: 6, label: HEAD, length: 0.08626429184528596, volume: 0.1306634608159892, height: 0.8668730650154799}
- {id: 7, label: ARM_A, length: 0.18741700010164916, volume: 0.11541062438951087,
  height: 0.8194852941176471}
- {id: 8, label: LEG_A, length: 0.2089021581786494, volume: 0.234052145164926, height: 0.26052128168340505}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 8]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
