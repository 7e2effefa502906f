id: syn-0974
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.15572457858643476, volume: 0.10712414876898901,
  height: 0.6696043869956915}
- {id: 1, label: LEG_B, length: 0.25380842034424306, volume: 0.25484546883184916,
  height: 0.27849588719153934}
- {id: 2, label: LOWBODY, length: 0.06587149582023358, volume: 0.1279029160118736,
  height: 0.6561561561561563}
- {id: 3, label: BODY, length: 0.015088058986428484, volume: 0.020429544264012577,
  height: 0.755255255255255}
- {id: 4, label: LEG_A, length: 0.21757326818146447, volume: 0.22856643967173043,
  height: 0.4546084546084548}
- {id: 5, label: HEAD_UPARM, length: 0.1033641341619772, volume: 0.16142832198358653,
  height: 0.8851351351351352}
- {id: 6, label: ARM_A, length: 0.14753441264997288, volume: 0.09647284791339271,
  height: 0.7004504504504504}
- {id: 7, label: UNLABELED, length: 0.02085220321531675, volume: 0.0006111402130260171,
  height: 0.5337837837837838}
- {id: 8, label: UNLABELED, length: 0.020183428053928754, volume: 0.0026191723415400735,
  height: 0.5270270270270271}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
