id: syn-3902
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1830
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1830
nodes:
- {id: 0, label: BODY_LEGS, length: 0.16885124453409128, volume: 0.42704962243797195,
  height: 0.49418604651162784}
- {id: 1, label: ARM_B, length: 0.18861373310840784, volume: 0.10342502696871628,
  height: 0.8090204369274138}
- {id: 2, label: BODY, length: 0.01669518708879388, volume: 0.01955231930960086, height: 0.6770025839793281}
- {id: 3, label: ARM_A, length: 0.18673263733916204, volume: 0.07982740021574973,
  height: 0.8325111580925534}
- {id: 4, label: HEAD, length: 0.08780915307537014, volume: 0.12405609492988133, height: 0.7846414728682171}
- {id: 5, label: LEG_B, length: 0.1787793700062362, volume: 0.12958468176914778, height: 0.16241560390097526}
- {id: 6, label: LEG_A, length: 0.17251867484793848, volume: 0.11650485436893204,
  height: 0.1631782945736434}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
