id: syn-1147
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.19498277637515118, volume: 0.11952226222885745,
  height: 0.8142762723066753}
- {id: 1, label: BODY, length: 0.05930682991498762, volume: 0.11504347062439622, height: 0.5458801498127342}
- {id: 2, label: HEAD, length: 0.09704727135256133, volume: 0.15429876174585053, height: 0.7297457125960969}
- {id: 3, label: LEG_A, length: 0.24406150999712597, volume: 0.28523755159392283,
  height: 0.2415730337078652}
- {id: 4, label: ARM_A, length: 0.11623750203093801, volume: 0.11126723456573283,
  height: 0.5821998817267889}
- {id: 5, label: LEG_A, length: 0.06552029269520276, volume: 0.11521910951084569,
  height: 0.4641313742437337}
- {id: 6, label: LEG_B, length: 0.027063250003751448, volume: 0.021867041362957758,
  height: 0.43745318352059925}
- {id: 7, label: LEG_A, length: 0.09860574443427132, volume: 0.049969263194871334,
  height: 0.3014981273408239}
- {id: 8, label: LOWARM_A, length: 0.033530649373991125, volume: 0.014314569245630982,
  height: 0.48234349919743175}
- {id: 9, label: LEG_B, length: 0.04636088678984096, volume: 0.010626152630192323,
  height: 0.44970572498662376}
- {id: 10, label: UNLABELED, length: 0.01728328703217837, volume: 0.0026345832967418982,
  height: 0.4676966292134831}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 8]
- [4, 9]
- [4, 10]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 9]
- [8, 9]
- [8, 10]
- [9, 10]
