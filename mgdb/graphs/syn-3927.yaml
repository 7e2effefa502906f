id: syn-3927
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2580
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2580
nodes:
- {id: 0, label: LEG_B, length: 0.23932113629159726, volume: 0.23004383052198166,
  height: 0.2744680851063829}
- {id: 1, label: LOWBODY, length: 0.08205627323585235, volume: 0.2316376676849515,
  height: 0.6908163265306124}
- {id: 2, label: LEG_A, length: 0.20856027141835853, volume: 0.1901979014477354, height: 0.39999999999999997}
- {id: 3, label: BODY, length: 0.018015740578308907, volume: 0.017399389029087525,
  height: 0.7888888888888889}
- {id: 4, label: ARM_A, length: 0.19006732392948045, volume: 0.10439633417452517,
  height: 0.7187500000000001}
- {id: 5, label: ARM_B, length: 0.1762199792402535, volume: 0.11156860140788949, height: 0.7936507936507936}
- {id: 6, label: HEAD, length: 0.08575927530614909, volume: 0.1147562757338292, height: 0.9034920634920636}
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
