id: syn-4305
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 240
nodes:
- {id: 0, label: HEAD, length: 0.07834051749640894, volume: 0.12209602478058854, height: 0.9285714285714287}
- {id: 1, label: ARM_A, length: 0.1218499696703675, volume: 0.08311822405782138, height: 0.773809523809524}
- {id: 2, label: BODY, length: 0.02479450593572215, volume: 0.017811048012390293,
  height: 0.8357142857142857}
- {id: 3, label: ARM_B, length: 0.16214582487851337, volume: 0.11344863190500774,
  height: 0.7534161490683231}
- {id: 4, label: BODY_LEGS, length: 0.16579869584304094, volume: 0.38990707279297887,
  height: 0.6424761904761905}
- {id: 5, label: LEG_B, length: 0.2181753562856417, volume: 0.1384873515745999, height: 0.2219887955182073}
- {id: 6, label: LEG_A, length: 0.22889512989030528, volume: 0.13513164687661333,
  height: 0.20514800514800516}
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
