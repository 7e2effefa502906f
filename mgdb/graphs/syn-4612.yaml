id: syn-4612
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2625
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2625
nodes:
- {id: 0, label: LEG_B, length: 0.2715658325565644, volume: 0.25792617552458263, height: 0.3345647437719049}
- {id: 1, label: LEG_A, length: 0.24083844479147135, volume: 0.24628580180732118,
  height: 0.379620267385687}
- {id: 2, label: BODY, length: 0.061108105585771746, volume: 0.13907183335886047,
  height: 0.7497584541062804}
- {id: 3, label: ARM_A, length: 0.1649307139388388, volume: 0.11334048093122989, height: 0.7606011808910361}
- {id: 4, label: UNLABELED, length: 0.014872304270737057, volume: 0.009036605912084546,
  height: 0.8115942028985507}
- {id: 5, label: ARM_B, length: 0.1568520139951597, volume: 0.10139378158982999, height: 0.7801099450274863}
- {id: 6, label: HEAD, length: 0.08983258486145698, volume: 0.1329453208760913, height: 0.904891304347826}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
