id: syn-4522
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 735
nodes:
- {id: 0, label: ARM_B, length: 0.198907849316182, volume: 0.08593816540328761, height: 0.7015566290928611}
- {id: 1, label: BODY_LEGS, length: 0.158015740053204, volume: 0.40056213269738516,
  height: 0.58006799069601}
- {id: 2, label: HEAD, length: 0.0927776901693957, volume: 0.1229878204582233, height: 0.897584541062802}
- {id: 3, label: LEG_B, length: 0.19029690082906034, volume: 0.1254577974618857, height: 0.18876364286992306}
- {id: 4, label: ARM_A, length: 0.1884922078009191, volume: 0.11975129886721743, height: 0.7489648033126295}
- {id: 5, label: LEG_A, length: 0.1715096118312387, volume: 0.14530278511200068, height: 0.1824476650563607}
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
