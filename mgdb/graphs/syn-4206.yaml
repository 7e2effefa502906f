id: syn-4206
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 840
nodes:
- {id: 0, label: ARM_A, length: 0.1338480251076983, volume: 0.09495839451786588, height: 0.6215236976106542}
- {id: 1, label: BODY, length: 0.09351498793039598, volume: 0.03181595692608908, height: 0.6629129129129129}
- {id: 2, label: HEAD, length: 0.08410813472189457, volume: 0.14194811551639744, height: 0.8909644939056702}
- {id: 3, label: LOWBODY, length: 0.11047833341236485, volume: 0.24657366617719037,
  height: 0.6217288717288719}
- {id: 4, label: ARM_B, length: 0.1196609510019712, volume: 0.10523739598629465, height: 0.6417792792792794}
- {id: 5, label: LEG_A, length: 0.21371053556718048, volume: 0.1860009789525208, height: 0.23661161161161148}
- {id: 6, label: LEG_B, length: 0.24467903225849463, volume: 0.19346549192364168,
  height: 0.2202812568666227}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
