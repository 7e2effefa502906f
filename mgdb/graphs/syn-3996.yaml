id: syn-3996
topology: ARM*2+BODY_LEGS+BODY_UPARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 150
nodes:
- {id: 0, label: LEG_A, length: 0.21756019203560636, volume: 0.1419296195299312, height: 0.22959322959322961}
- {id: 1, label: BODY_UPARM, length: 0.07647902424483309, volume: 0.12933385274639658,
  height: 0.7905405405405407}
- {id: 2, label: HEAD_UPARM, length: 0.07557626723520963, volume: 0.14465653811193352,
  height: 0.9324324324324326}
- {id: 3, label: LEG_B, length: 0.21827733800915647, volume: 0.1275159070250617, height: 0.20411840411840412}
- {id: 4, label: ARM_B, length: 0.14987584326388242, volume: 0.09154655239579275,
  height: 0.735872235872236}
- {id: 5, label: ARM_A, length: 0.13140433594089168, volume: 0.07998961173873523,
  height: 0.6201991465149359}
- {id: 6, label: BODY_LEGS, length: 0.13082699927042035, volume: 0.2850279184521491,
  height: 0.5808665808665807}
edges:
- [0, 3]
- [0, 6]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 4]
- [3, 6]
- [5, 6]
