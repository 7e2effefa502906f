id: syn-3848
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 300
nodes:
- {id: 0, label: LEG_A, length: 0.24420475109906317, volume: 0.22964619229251612,
  height: 0.27729468599033813}
- {id: 1, label: LOWBODY, length: 0.09406631689310681, volume: 0.211100881231093,
  height: 0.7101449275362319}
- {id: 2, label: LEG_B, length: 0.24993060518781887, volume: 0.25503090885176904,
  height: 0.3257246376811594}
- {id: 3, label: ARM_A, length: 0.14397170516454968, volume: 0.08943837958700514,
  height: 0.7240338164251208}
- {id: 4, label: BODY, length: 0.015610442177083704, volume: 0.012100486650006577,
  height: 0.8405797101449275}
- {id: 5, label: HEAD, length: 0.07517232074836454, volume: 0.1192950151256083, height: 0.9386845039018953}
- {id: 6, label: ARM_B, length: 0.17704385873001324, volume: 0.08338813626200184,
  height: 0.7545893719806764}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
