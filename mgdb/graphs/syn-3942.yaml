id: syn-3942
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3030
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3030
nodes:
- {id: 0, label: LEG_B, length: 0.23187220646122622, volume: 0.17871306127670464,
  height: 0.33898305084745756}
- {id: 1, label: LOWBODY, length: 0.11326288701128032, volume: 0.29730075476525525,
  height: 0.8154425612052731}
- {id: 2, label: LEG_A, length: 0.21879789207372605, volume: 0.1756428297300755, height: 0.40832049306625573}
- {id: 3, label: BODY, length: 0.015332430050998085, volume: 0.010873736727644877,
  height: 0.943502824858757}
- {id: 4, label: ARM_A, length: 0.17804026842024023, volume: 0.10093386209543304,
  height: 0.8550555230859148}
- {id: 5, label: ARM_B, length: 0.16127872987457248, volume: 0.1078418830753486, height: 0.8361581920903954}
- {id: 6, label: HEAD, length: 0.08141558610795663, volume: 0.1286938723295382, height: 0.9932203389830511}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
