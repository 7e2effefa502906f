id: syn-3870
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 960
nodes:
- {id: 0, label: LEG_B, length: 0.2318859424282646, volume: 0.23773297831875237, height: 0.3835555555555553}
- {id: 1, label: LEG_A, length: 0.25156903188084395, volume: 0.23722581463167236,
  height: 0.37272727272727263}
- {id: 2, label: BODY, length: 0.08091798100054029, volume: 0.19589197413465192, height: 0.8578571428571428}
- {id: 3, label: ARM_A, length: 0.1488153597965933, volume: 0.10168631925954101, height: 0.7873076923076923}
- {id: 4, label: ARM_B, length: 0.16445124043911924, volume: 0.09306453657918093,
  height: 0.7344444444444443}
- {id: 5, label: HEAD, length: 0.09429726599846303, volume: 0.13351084062381133, height: 0.9523529411764704}
- {id: 6, label: UNLABELED, length: 0.028063178456175633, volume: 0.0008875364523900088,
  height: 0.5}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
