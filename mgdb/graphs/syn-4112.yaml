id: syn-4112
topology: ARM*2+BODY+BODY_LEGS+HEAD/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 690
nodes:
- {id: 0, label: UNLABELED, length: 0.029989078580900535, volume: 0.0010651045133803756,
  height: 0.9049999999999999}
- {id: 1, label: ARM_A, length: 0.17702557519802556, volume: 0.09253095459992013,
  height: 0.8648148148148149}
- {id: 2, label: BODY_LEGS, length: 0.26268977443878894, volume: 0.11236852616162962,
  height: 0.12790697674418602}
- {id: 3, label: BODY_LEGS, length: 0.27769680881428266, volume: 0.5984555984555985,
  height: 0.5314311594202897}
- {id: 4, label: HEAD, length: 0.0720638001648738, volume: 0.10358141392624153, height: 0.925}
- {id: 5, label: BODY, length: 0.019260844590478204, volume: 0.01091732126214885,
  height: 0.8361111111111111}
- {id: 6, label: ARM_B, length: 0.1612741182126502, volume: 0.08108108108108109, height: 0.7451388888888889}
edges:
- [0, 1]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
