id: syn-4512
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1995
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1995
nodes:
- {id: 0, label: ARM_B, length: 0.16500487664072078, volume: 0.0899749373433584, height: 0.820445837687217}
- {id: 1, label: HEAD, length: 0.08029481040342788, volume: 0.13358395989974936, height: 0.7847707847707848}
- {id: 2, label: BODY, length: 0.018302315935641952, volume: 0.015037593984962407,
  height: 0.7011784511784511}
- {id: 3, label: LEG_B, length: 0.22697767677821676, volume: 0.22088554720133668,
  height: 0.24092274092274094}
- {id: 4, label: LOWBODY, length: 0.07007228718619382, volume: 0.13659147869674185,
  height: 0.5982744107744107}
- {id: 5, label: LOWBODY, length: 0.055273332733512585, volume: 0.05597326649958229,
  height: 0.6405723905723905}
- {id: 6, label: ARM_A, length: 0.14484444277480418, volume: 0.09440267335004177,
  height: 0.8007246376811593}
- {id: 7, label: LEG_A, length: 0.23923025754748206, volume: 0.25355054302422725,
  height: 0.2750677506775067}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
