id: syn-3805
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1650
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1650
nodes:
- {id: 0, label: LEG_A, length: 0.20179774734934786, volume: 0.11283896671379001,
  height: 0.16207495656490445}
- {id: 1, label: ARM_A, length: 0.19487558402617244, volume: 0.1111682303045881, height: 0.7333605553287054}
- {id: 2, label: BODY_LEGS, length: 0.1824263151734878, volume: 0.4454440303302918,
  height: 0.5756856540084387}
- {id: 3, label: UNLABELED, length: 0.013714198352380911, volume: 0.006425909266161162,
  height: 0.7848101265822784}
- {id: 4, label: HEAD, length: 0.09364640402354732, volume: 0.1304459581030716, height: 0.8987341772151898}
- {id: 5, label: LEG_B, length: 0.1911492601836185, volume: 0.10821231204215398, height: 0.16319185902208982}
- {id: 6, label: ARM_B, length: 0.12239049089144535, volume: 0.08546459323994346,
  height: 0.7259493670886076}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
