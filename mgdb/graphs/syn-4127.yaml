id: syn-4127
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.17961488447092758, volume: 0.10900292881701258,
  height: 0.7516666666666668}
- {id: 1, label: LEG_B, length: 0.1854626267755183, volume: 0.13026868712593911, height: 0.20444444444444446}
- {id: 2, label: BODY_LEGS, length: 0.18695025610572988, volume: 0.437412453839297,
  height: 0.6135483870967743}
- {id: 3, label: HEAD, length: 0.07333499042672934, volume: 0.11205908569973257, height: 0.9128571428571428}
- {id: 4, label: LEG_A, length: 0.1886825275460677, volume: 0.11511524258245255, height: 0.1945098039215686}
- {id: 5, label: ARM_A, length: 0.18595471467502725, volume: 0.09614160193556602,
  height: 0.68752688172043}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
