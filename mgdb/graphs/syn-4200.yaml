id: syn-4200
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 870
nodes:
- {id: 0, label: BODY, length: 0.05071993419028173, volume: 0.06857887874837028, height: 0.7143640350877194}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.10901120685270595, volume: 0.1867014341590613,
  height: 0.8811172668513388}
- {id: 2, label: ARM_B, length: 0.15222736920373905, volume: 0.10247718383311603,
  height: 0.6460160818713451}
- {id: 3, label: ARM_A, length: 0.11537840517765449, volume: 0.0664928292046936, height: 0.613157894736842}
- {id: 4, label: LOWBODY, length: 0.05172911848634491, volume: 0.0984354628422425,
  height: 0.6184210526315789}
- {id: 5, label: LEG_B, length: 0.2502307400801497, volume: 0.25345501955671446, height: 0.34487534626038774}
- {id: 6, label: LEG_A, length: 0.2707032260091241, volume: 0.22385919165580181, height: 0.2828947368421052}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
