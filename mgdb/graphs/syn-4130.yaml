id: syn-4130
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_A, length: 0.16069407220103885, volume: 0.08908229873288111,
  height: 0.9770844350431873}
- {id: 1, label: HEAD, length: 0.05720820258933402, volume: 0.11583258671445028, height: 0.9732240437158468}
- {id: 2, label: BODY, length: 0.021724389508751156, volume: 0.029438115960578524,
  height: 0.8961748633879781}
- {id: 3, label: ARM_B, length: 0.1940424454464688, volume: 0.1132727505439652, height: 0.7348946135831381}
- {id: 4, label: LOWBODY, length: 0.08638051702135209, volume: 0.20427492640471012,
  height: 0.762841530054645}
- {id: 5, label: LEG_B, length: 0.2391504744365822, volume: 0.22782541917317295, height: 0.3096539162112931}
- {id: 6, label: LEG_A, length: 0.240799898796473, volume: 0.22027390247024192, height: 0.4761723217689669}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
