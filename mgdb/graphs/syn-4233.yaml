id: syn-4233
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_A, length: 0.22680214851911826, volume: 0.10464480874316939,
  height: 0.693167701863354}
- {id: 1, label: BODY_LEGS, length: 0.25177552619605803, volume: 0.5837431693989071,
  height: 0.4997584541062802}
- {id: 2, label: UNLABELED, length: 0.01603220479545268, volume: 0.006693989071038251,
  height: 0.7971014492753623}
- {id: 3, label: HEAD, length: 0.0863678150629328, volume: 0.11352459016393443, height: 0.9057971014492754}
- {id: 4, label: ARM_B, length: 0.19375182797293722, volume: 0.08811475409836066,
  height: 0.7458193979933109}
- {id: 5, label: LEG_B, length: 0.10793605229764848, volume: 0.04344262295081967,
  height: 0.09065075305484514}
- {id: 6, label: LEG_A, length: 0.11733442515585253, volume: 0.0598360655737705, height: 0.1119636260301222}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
