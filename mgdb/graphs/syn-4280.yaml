id: syn-4280
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_B, length: 0.13907389589661429, volume: 0.12318464730290454,
  height: 0.7094143810229799}
- {id: 1, label: HEAD, length: 0.08865546881281994, volume: 0.13770746887966806, height: 0.9084507042253522}
- {id: 2, label: UNLABELED, length: 0.016881659685946734, volume: 0.006872406639004148,
  height: 0.8028169014084506}
- {id: 3, label: BODY, length: 0.09721963498402551, volume: 0.2230290456431535, height: 0.676056338028169}
- {id: 4, label: LEG_B, length: 0.2469629377817435, volume: 0.22147302904564314, height: 0.29577464788732394}
- {id: 5, label: ARM_A, length: 0.15057943152983053, volume: 0.08389522821576763,
  height: 0.7288732394366197}
- {id: 6, label: LEG_A, length: 0.2606269713090194, volume: 0.20383817427385892, height: 0.263124199743918}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
