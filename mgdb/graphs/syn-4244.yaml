id: syn-4244
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 210
nodes:
- {id: 0, label: UNLABELED, length: 0.021662135035561365, volume: 0.003263281555932646,
  height: 0.6974358974358973}
- {id: 1, label: UNLABELED, length: 0.018790712067649252, volume: 0.0007831875734238351,
  height: 0.6762820512820513}
- {id: 2, label: ARM_B, length: 0.16649096834640276, volume: 0.0937214462863856, height: 0.7654320987654321}
- {id: 3, label: LEG_B, length: 0.21301034776711972, volume: 0.20584780054823132,
  height: 0.2916666666666667}
- {id: 4, label: BODY, length: 0.1115641377751657, volume: 0.30361571596397335, height: 0.6223776223776223}
- {id: 5, label: HEAD, length: 0.08763193866733619, volume: 0.11356219814645607, height: 0.8903133903133903}
- {id: 6, label: LEG_A, length: 0.2252499299649577, volume: 0.1721707348910064, height: 0.22619047619047616}
- {id: 7, label: ARM_A, length: 0.15559983037580732, volume: 0.10703563503459078,
  height: 0.8318540433925049}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
