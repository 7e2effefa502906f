id: syn-4403
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1710
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1710
nodes:
- {id: 0, label: ARM_B, length: 0.1800061901116259, volume: 0.10706806282722515, height: 0.8514787550045202}
- {id: 1, label: LEG_B, length: 0.2233329964534009, volume: 0.16832460732984297, height: 0.1932949666575317}
- {id: 2, label: BODY_LEGS, length: 0.1324246973130608, volume: 0.36675392670157075,
  height: 0.562247191011236}
- {id: 3, label: HEAD, length: 0.07951371235905136, volume: 0.1092931937172775, height: 0.8079900124843945}
- {id: 4, label: LEG_A, length: 0.21985556830258857, volume: 0.1606020942408377, height: 0.20796372954859055}
- {id: 5, label: ARM_A, length: 0.1648668354602724, volume: 0.08795811518324609, height: 0.7225468164794007}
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
