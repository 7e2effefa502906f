id: syn-4352
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 180
nodes:
- {id: 0, label: UNLABELED, length: 0.019913452429813995, volume: 0.001162340178225494,
  height: 0.9666666666666667}
- {id: 1, label: UNLABELED, length: 0.013936938653117854, volume: 0.0006457445434586078,
  height: 0.9833333333333333}
- {id: 2, label: ARM_B, length: 0.18400585361681385, volume: 0.10796848766627923,
  height: 0.8202256944444445}
- {id: 3, label: HEAD, length: 0.07409695512848283, volume: 0.11300529510525636, height: 0.7883333333333333}
- {id: 4, label: BODY_LEGS, length: 0.12611606611653786, volume: 0.38835076843600674,
  height: 0.5449588477366255}
- {id: 5, label: LEG_B, length: 0.20269505696036516, volume: 0.15407464806922383,
  height: 0.19002849002848998}
- {id: 6, label: ARM_A, length: 0.1772548646403307, volume: 0.0772310473976495, height: 0.7864695340501795}
- {id: 7, label: LEG_A, length: 0.20198081245453764, volume: 0.1575616686039003, height: 0.18555555555555553}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
