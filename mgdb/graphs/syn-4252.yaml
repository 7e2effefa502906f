id: syn-4252
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 450
nodes:
- {id: 0, label: ARM_B, length: 0.16259512619086058, volume: 0.09648898001025115,
  height: 0.8115226337448561}
- {id: 1, label: HEAD, length: 0.08879673526181141, volume: 0.10802152742183496, height: 0.8999999999999999}
- {id: 2, label: ARM_A, length: 0.19302921114053348, volume: 0.10289595079446438,
  height: 0.7632323232323232}
- {id: 3, label: BODY_LEGS, length: 0.14367794807231452, volume: 0.398257303946694,
  height: 0.5866666666666666}
- {id: 4, label: UNLABELED, length: 0.013750874404480971, volume: 0.007688364941055869,
  height: 0.7866666666666666}
- {id: 5, label: LEG_A, length: 0.17555023692102992, volume: 0.13454638646847772,
  height: 0.1823529411764706}
- {id: 6, label: LEG_B, length: 0.19868144569023838, volume: 0.1515889287544849, height: 0.2154954954954955}
- {id: 7, label: UNLABELED, length: 0.023918422318730738, volume: 0.0005125576627370579,
  height: 0.8788888888888887}
edges:
- [0, 1]
- [0, 4]
- [0, 7]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
