id: syn-4628
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1005
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1005
nodes:
- {id: 0, label: LEG_B, length: 0.2560836085228289, volume: 0.24955357142857143, height: 0.30405405405405406}
- {id: 1, label: BODY, length: 0.08173708859909495, volume: 0.17604166666666668, height: 0.7027027027027026}
- {id: 2, label: LEG_A, length: 0.21986526490212294, volume: 0.25171130952380955,
  height: 0.38475975975975985}
- {id: 3, label: ARM_B, length: 0.16388670678819262, volume: 0.10580357142857143,
  height: 0.8033550792171482}
- {id: 4, label: UNLABELED, length: 0.013467283131233075, volume: 0.006622023809523809,
  height: 0.8108108108108107}
- {id: 5, label: HEAD, length: 0.0801776281682736, volume: 0.11696428571428572, height: 0.9121621621621623}
- {id: 6, label: ARM_A, length: 0.18478241988825403, volume: 0.09330357142857142,
  height: 0.6761261261261261}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
