id: syn-4523
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2355
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2355
nodes:
- {id: 0, label: ARM_B, length: 0.1518968025333248, volume: 0.1240497581202488, height: 0.7528169014084507}
- {id: 1, label: LEG_B, length: 0.1905980133717285, volume: 0.13009675190048375, height: 0.19718309859154928}
- {id: 2, label: BODY_LEGS, length: 0.16489049703107542, volume: 0.36964409122322045,
  height: 0.5637280472961224}
- {id: 3, label: UNLABELED, length: 0.017996153887167313, volume: 0.008465791292328956,
  height: 0.7730829420970267}
- {id: 4, label: HEAD_UPARM, length: 0.10733581266454541, volume: 0.15454388389771942,
  height: 0.8943661971830986}
- {id: 5, label: LEG_A, length: 0.19657727505583683, volume: 0.12975120939875606,
  height: 0.19014084507042253}
- {id: 6, label: ARM_A, length: 0.1707054454563217, volume: 0.08344851416724258, height: 0.7298513302034428}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
