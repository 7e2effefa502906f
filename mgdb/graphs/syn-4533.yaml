id: syn-4533
topology: ARM+ARM_C+FULL+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 915
nodes:
- {id: 0, label: UNLABELED, length: 0.024875813214442644, volume: 0.0012573344509639566,
  height: 0.9833333333333333}
- {id: 1, label: LEG_A, length: 0.25761036614628685, volume: 0.1679798826487846, height: 0.2198653198653199}
- {id: 2, label: UNLABELED, length: 0.03843057885214457, volume: 0.0013411567476948872,
  height: 0.9733333333333333}
- {id: 3, label: FULL, length: 0.28326472760634824, volume: 0.606202849958089, height: 0.7682098765432099}
- {id: 4, label: UNLABELED, length: 0.02600018323185456, volume: 0.004358759430008383,
  height: 0.9833333333333333}
- {id: 5, label: LEG_B, length: 0.22882465075751998, volume: 0.14216261525565804,
  height: 0.22574074074074077}
- {id: 6, label: ARM_C, length: 0.07683501480378603, volume: 0.04115674769488685,
  height: 0.9954545454545454}
- {id: 7, label: UNLABELED, length: 0.03554494322318476, volume: 0.004191114836546522,
  height: 0.95}
- {id: 8, label: ARM_A, length: 0.02861372216443234, volume: 0.03134953897736798,
  height: 0.9699999999999998}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 6]
- [4, 7]
- [6, 7]
- [6, 8]
