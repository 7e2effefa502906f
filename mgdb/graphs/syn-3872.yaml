id: syn-3872
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 930
nodes:
- {id: 0, label: LEG_A, length: 0.025985855162775854, volume: 0.022769690182904066,
  height: 0.23703703703703707}
- {id: 1, label: BODY_LEGS, length: 0.09709683948927893, volume: 0.10824934677118325,
  height: 0.12037037037037042}
- {id: 2, label: BODY_LEGS, length: 0.28660626871270084, volume: 0.5473435361453278,
  height: 0.6097883597883598}
- {id: 3, label: ARM_A, length: 0.2044722729012697, volume: 0.10464103521214382, height: 0.7805212620027435}
- {id: 4, label: ARM_B, length: 0.2224541702507069, volume: 0.09033221351250464, height: 0.7490421455938698}
- {id: 5, label: LOWBODY, length: 0.03428119505168101, volume: 0.02799552071668533,
  height: 0.9333333333333335}
- {id: 6, label: BODY, length: 0.05932486508849094, volume: 0.013437849944008958,
  height: 0.8518518518518519}
- {id: 7, label: HEAD, length: 0.06977853334309579, volume: 0.085230807515242, height: 0.9646464646464648}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
