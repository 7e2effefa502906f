id: syn-0528
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1673717555357299, volume: 0.09857255254580197, height: 0.8526881720430108}
- {id: 1, label: BODY, length: 0.07833984521495448, volume: 0.19838147690232666, height: 0.6462365591397848}
- {id: 2, label: HEAD, length: 0.1372905005737591, volume: 0.12588512981904013, height: 0.9402628434886499}
- {id: 3, label: LEG_B, length: 0.2235262923400463, volume: 0.24615038777115886, height: 0.265704584040747}
- {id: 4, label: ARM_A, length: 0.16854070817477493, volume: 0.09980892435652468,
  height: 0.852757544224766}
- {id: 5, label: LEG_A, length: 0.22493089816073547, volume: 0.2312015286051478, height: 0.2647521636506687}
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
