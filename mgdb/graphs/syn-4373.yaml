id: syn-4373
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1080
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1080
nodes:
- {id: 0, label: ARM_A, length: 0.16191181036398183, volume: 0.10715703135335364,
  height: 0.5986590038314176}
- {id: 1, label: HEAD, length: 0.08326318067830467, volume: 0.11654980817568462, height: 0.775323275862069}
- {id: 2, label: BODY, length: 0.08684313863441631, volume: 0.20597962693477975, height: 0.5808788314176245}
- {id: 3, label: LEG_A, length: 0.23995402648634595, volume: 0.24064029633549414,
  height: 0.2257204730967848}
- {id: 4, label: ARM_B, length: 0.16776092759916145, volume: 0.08691625876438684,
  height: 0.8310983397190295}
- {id: 5, label: LEG_B, length: 0.23335673305977658, volume: 0.2419632226484985, height: 0.23124733929331617}
- {id: 6, label: UNLABELED, length: 0.026910183178013216, volume: 0.0007937557878026194,
  height: 0.986206896551724}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 6]
