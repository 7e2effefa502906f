id: syn-4045
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1620
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1620
nodes:
- {id: 0, label: ARM_B, length: 0.17564834547941172, volume: 0.10586606243705941,
  height: 0.8227098571926159}
- {id: 1, label: BODY_LEGS, length: 0.1267924642795246, volume: 0.33559919436052366,
  height: 0.5498462889767238}
- {id: 2, label: LEG_B, length: 0.20732748294437078, volume: 0.17711480362537765,
  height: 0.26094276094276087}
- {id: 3, label: BODY, length: 0.015524493496130888, volume: 0.017119838872104734,
  height: 0.7407407407407406}
- {id: 4, label: HEAD, length: 0.08711742049999996, volume: 0.11090130916414905, height: 0.8636363636363635}
- {id: 5, label: LEG_A, length: 0.22927650745649977, volume: 0.17623363544813694,
  height: 0.2480063795853269}
- {id: 6, label: ARM_A, length: 0.15831328584406232, volume: 0.07716515609264854,
  height: 0.8624708624708622}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
