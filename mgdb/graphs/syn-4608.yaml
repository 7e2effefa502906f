id: syn-4608
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1905
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1905
nodes:
- {id: 0, label: UNLABELED, length: 0.015088708897202811, volume: 0.00036965843560550054,
  height: 0.9811507936507936}
- {id: 1, label: ARM_B, length: 0.1557149710614177, volume: 0.09988170930060623, height: 0.7843915343915342}
- {id: 2, label: UNLABELED, length: 0.019798884333266823, volume: 0.0008132485583321011,
  height: 0.9811507936507936}
- {id: 3, label: HEAD, length: 0.10913903259016024, volume: 0.1330770368179802, height: 0.7792207792207791}
- {id: 4, label: UNLABELED, length: 0.040387729459030866, volume: 0.00739316871211001,
  height: 0.9523809523809523}
- {id: 5, label: ARM_A, length: 0.14309334997991616, volume: 0.09352358420819162,
  height: 0.771978021978022}
- {id: 6, label: BODY, length: 0.08837676319219362, volume: 0.2322933609344965, height: 0.5361811391223156}
- {id: 7, label: LEG_A, length: 0.22160921962224073, volume: 0.2288925033269259, height: 0.19564414913252123}
- {id: 8, label: LEG_B, length: 0.20679134086457104, volume: 0.20375572970575187,
  height: 0.20908919123204836}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
