id: syn-4052
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1830
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1830
nodes:
- {id: 0, label: ARM_B, length: 0.1590442062883044, volume: 0.09363702096890816, height: 0.7131313131313131}
- {id: 1, label: LEG_A, length: 0.19359991446161487, volume: 0.1329235960472403, height: 0.12780748663101604}
- {id: 2, label: BODY, length: 0.012151494519669851, volume: 0.012051096649795132,
  height: 0.5636363636363638}
- {id: 3, label: HEAD, length: 0.07218959330116793, volume: 0.10315738732224632, height: 0.709090909090909}
- {id: 4, label: LEG_A, length: 0.042501993130052075, volume: 0.03723788864786695,
  height: 0.3045454545454546}
- {id: 5, label: BODY_LEGS, length: 0.14089745727337724, volume: 0.41455772475295255,
  height: 0.33986013986013985}
- {id: 6, label: ARM_A, length: 0.2026492146397451, volume: 0.08532176428054952, height: 0.7513368983957219}
- {id: 7, label: LEG_B, length: 0.1769661263860686, volume: 0.12111352133044108, height: 0.14721407624633426}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [1, 7]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
