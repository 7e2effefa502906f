id: syn-4343
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:1050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 1050
nodes:
- {id: 0, label: ARM_A, length: 0.11950224969060737, volume: 0.07693309034105703,
  height: 0.6926169590643274}
- {id: 1, label: HEAD_UPARM, length: 0.10684476220514944, volume: 0.16896641499609477,
  height: 0.9023148148148148}
- {id: 2, label: LEG_A, length: 0.24869167213060325, volume: 0.17742775318927365,
  height: 0.23814363143631434}
- {id: 3, label: BODY, length: 0.12579686828475922, volume: 0.280786253579797, height: 0.6531084656084656}
- {id: 4, label: LEG_B, length: 0.22264456185882286, volume: 0.17925019526165062,
  height: 0.29003267973856206}
- {id: 5, label: ARM_B, length: 0.17651988583005776, volume: 0.11663629263212706,
  height: 0.6812996031746033}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
