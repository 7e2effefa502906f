id: syn-3916
topology: ARM*2+BODY+BODY_UPARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2370
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2370
nodes:
- {id: 0, label: LEG_A, length: 0.25290283690027254, volume: 0.22232423924449107,
  height: 0.2703801362337947}
- {id: 1, label: ARM_A, length: 0.11621416943425934, volume: 0.08971668415529906,
  height: 0.6470588235294117}
- {id: 2, label: BODY, length: 0.04138045382179875, volume: 0.09575026232948583, height: 0.5933075933075933}
- {id: 3, label: BODY_UPARM, length: 0.08788068611284504, volume: 0.1483473242392445,
  height: 0.722972972972973}
- {id: 4, label: LEG_B, length: 0.2337080576919153, volume: 0.2195697796432319, height: 0.28389928389928387}
- {id: 5, label: HEAD_UPARM, length: 0.08810766311448105, volume: 0.13050891920251836,
  height: 0.9054054054054054}
- {id: 6, label: ARM_B, length: 0.17980613292442812, volume: 0.09378279118572928,
  height: 0.7347347347347347}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
