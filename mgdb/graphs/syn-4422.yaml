id: syn-4422
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2550
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2550
nodes:
- {id: 0, label: ARM_A, length: 0.16066774258057986, volume: 0.11129032258064515,
  height: 0.7178600823045267}
- {id: 1, label: HEAD, length: 0.08556114640754887, volume: 0.11599462365591397, height: 0.9130158730158731}
- {id: 2, label: LOWBODY, length: 0.07300596837177172, volume: 0.18629032258064515,
  height: 0.6672592592592594}
- {id: 3, label: BODY, length: 0.022824915415019804, volume: 0.031451612903225803,
  height: 0.7944444444444443}
- {id: 4, label: ARM_B, length: 0.15854206676517496, volume: 0.07580645161290321,
  height: 0.9226984126984129}
- {id: 5, label: LEG_A, length: 0.25212822745494345, volume: 0.23776881720430107,
  height: 0.28059259259259245}
- {id: 6, label: LEG_B, length: 0.24726993300496125, volume: 0.24139784946236556,
  height: 0.2872727272727272}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
