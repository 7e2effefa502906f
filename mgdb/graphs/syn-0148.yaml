id: syn-0148
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.14326663116332655, volume: 0.1015101977269189, height: 0.6827838827838827}
- {id: 1, label: LEG_B, length: 0.25710064120822584, volume: 0.23306865950490427,
  height: 0.24858299595141695}
- {id: 2, label: BODY, length: 0.08558460963437518, volume: 0.21080491981939903, height: 0.6240384615384615}
- {id: 3, label: HEAD, length: 0.08965058238088845, volume: 0.11521096061030671, height: 0.8836538461538461}
- {id: 4, label: ARM_A, length: 0.17158745672343084, volume: 0.10010898334111787,
  height: 0.6752136752136751}
- {id: 5, label: LEG_A, length: 0.2528100788897531, volume: 0.23929627899735326, height: 0.2575091575091575}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
