id: syn-4439
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_B, length: 0.15795396802570963, volume: 0.09921702960606803,
  height: 0.6572972972972974}
- {id: 1, label: HEAD, length: 0.10748906805242624, volume: 0.15133349645216543, height: 0.891891891891892}
- {id: 2, label: BODY, length: 0.023563721716990338, volume: 0.016271103498898952,
  height: 0.7635135135135135}
- {id: 3, label: LEG_B, length: 0.29543628297261143, volume: 0.25581110839246396,
  height: 0.28522139160437027}
- {id: 4, label: ARM_A, length: 0.03553507188910573, volume: 0.07230242231465622,
  height: 0.7548262548262545}
- {id: 5, label: LOWBODY, length: 0.07453734324588843, volume: 0.13371666258869588,
  height: 0.668918918918919}
- {id: 6, label: LEG_A, length: 0.3054845440972682, volume: 0.2713481771470517, height: 0.27440706012134586}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
