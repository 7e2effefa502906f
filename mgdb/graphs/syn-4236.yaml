id: syn-4236
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 840
nodes:
- {id: 0, label: ARM_B, length: 0.1941995793853638, volume: 0.10394956902097002, height: 0.6919831223628693}
- {id: 1, label: BODY_LEGS, length: 0.14125347285080242, volume: 0.32664350958445904,
  height: 0.6329113924050632}
- {id: 2, label: LEG_B, length: 0.2192717567870353, volume: 0.16016981860285603, height: 0.2468354430379747}
- {id: 3, label: UNLABELED, length: 0.01340580935329905, volume: 0.004374115528110125,
  height: 0.7848101265822784}
- {id: 4, label: HEAD, length: 0.09363989536297078, volume: 0.12929370899266693, height: 0.8987341772151898}
- {id: 5, label: LEG_A, length: 0.20669180498538298, volume: 0.16209957545349288,
  height: 0.3022151898734177}
- {id: 6, label: ARM_A, length: 0.13153768127514556, volume: 0.113469702817445, height: 0.6881472957422325}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
