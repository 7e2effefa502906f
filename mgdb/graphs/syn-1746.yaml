id: syn-1746
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1660367728787352, volume: 0.10185617013338308, height: 0.6929941990182954}
- {id: 1, label: HEAD, length: 0.07725710612071522, volume: 0.1165936013431583, height: 0.8313253012048194}
- {id: 2, label: LOWBODY, length: 0.07315650175229109, volume: 0.19009420762988527,
  height: 0.608433734939759}
- {id: 3, label: LEG_B, length: 0.23884831039330875, volume: 0.23785094674004292,
  height: 0.25354752342704145}
- {id: 4, label: BODY, length: 0.02339337136318407, volume: 0.03348568230575506, height: 0.7228915662650602}
- {id: 5, label: ARM_A, length: 0.18142144853444744, volume: 0.08609271523178808,
  height: 0.8977980889073537}
- {id: 6, label: LEG_A, length: 0.23988648895731832, volume: 0.23402667661598733,
  height: 0.24250192258395278}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
