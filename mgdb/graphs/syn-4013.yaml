id: syn-4013
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 840
nodes:
- {id: 0, label: LEG_B, length: 0.22212724752757151, volume: 0.2082042384434255, height: 0.3245614035087719}
- {id: 1, label: LOWBODY, length: 0.09237763764651426, volume: 0.2451357045482712,
  height: 0.7415204678362575}
- {id: 2, label: LEG_A, length: 0.23930944507547897, volume: 0.1868880902218367, height: 0.3067926225820962}
- {id: 3, label: ARM_B, length: 0.1393108590456324, volume: 0.10769612095674808, height: 0.7086193745232648}
- {id: 4, label: BODY, length: 0.023495294794145884, volume: 0.03296567108687571,
  height: 0.8377192982456141}
- {id: 5, label: HEAD, length: 0.09340336143291901, volume: 0.135208823893915, height: 0.9239766081871347}
- {id: 6, label: ARM_A, length: 0.18997615447773802, volume: 0.08390135084892801,
  height: 0.6775559588626738}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
