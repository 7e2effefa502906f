id: syn-1305
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.2226392265370715, volume: 0.1950993377483444, height: 0.2503453992815694}
- {id: 1, label: ARM_B, length: 0.19425015287784636, volume: 0.15271523178807947,
  height: 0.7298701298701298}
- {id: 2, label: UNLABELED, length: 0.011594260390246908, volume: 0.009271523178807946,
  height: 0.5584415584415584}
- {id: 3, label: BODY, length: 0.07814898905831334, volume: 0.1866225165562914, height: 0.6825396825396826}
- {id: 4, label: HEAD, length: 0.06827961157681778, volume: 0.11271523178807948, height: 0.908225108225108}
- {id: 5, label: UNLABELED, length: 0.011594260390246908, volume: 0.009271523178807946,
  height: 0.5584415584415584}
- {id: 6, label: ARM_A, length: 0.1942501528778464, volume: 0.15165562913907285, height: 0.7298701298701299}
- {id: 7, label: LEG_A, length: 0.21924334629161077, volume: 0.18264900662251657,
  height: 0.2503453992815694}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
