id: syn-3943
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3180
nodes:
- {id: 0, label: LEG_B, length: 0.2176462440823371, volume: 0.2417465388711395, height: 0.4627634660421547}
- {id: 1, label: LEG_A, length: 0.2847396644715151, volume: 0.23375931842385517, height: 0.33100802232298554}
- {id: 2, label: LOWBODY, length: 0.07570307967742305, volume: 0.16773162939297126,
  height: 0.7863884749130651}
- {id: 3, label: BODY, length: 0.018844716063001993, volume: 0.020633652822151224,
  height: 0.8834244080145719}
- {id: 4, label: ARM_A, length: 0.16390331816365644, volume: 0.1110223642172524, height: 0.8016848816029144}
- {id: 5, label: ARM_B, length: 0.14635860657373992, volume: 0.08839190628328009,
  height: 0.8327868852459017}
- {id: 6, label: HEAD, length: 0.09280437096832642, volume: 0.13671458998935038, height: 0.9713114754098361}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
