id: syn-1727
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19496395843717707, volume: 0.1140927003190092, height: 0.7359653506580043}
- {id: 1, label: LEG_B, length: 0.2408007118878575, volume: 0.24047663726778007, height: 0.2773752012882448}
- {id: 2, label: LOWBODY, length: 0.06315826586179318, volume: 0.13013698630136986,
  height: 0.5942028985507247}
- {id: 3, label: BODY, length: 0.030075471273935436, volume: 0.036779883655470066,
  height: 0.7120772946859903}
- {id: 4, label: LEG_A, length: 0.26085145415961997, volume: 0.24160255207355974,
  height: 0.2619300106044539}
- {id: 5, label: HEAD_UPARM, length: 0.10244927759384341, volume: 0.15584537436667292,
  height: 0.8765432098765432}
- {id: 6, label: ARM_A, length: 0.10770086078577344, volume: 0.0810658660161381, height: 0.6353928299008389}
edges:
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
